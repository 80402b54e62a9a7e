#include "common/mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lqapp {

Bounds bounds_of(const Mesh& mesh)
{
    Bounds b;
    const std::size_t n = mesh.vertex_count();
    if (n == 0)
        return b;
    const float* p = mesh.positions.data();
    b.min = {p[0], p[1], p[2]};
    b.max = b.min;
    for (std::size_t i = 1; i < n; ++i) {
        const double x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
        b.min = {std::min(b.min.x, x), std::min(b.min.y, y), std::min(b.min.z, z)};
        b.max = {std::max(b.max.x, x), std::max(b.max.y, y), std::max(b.max.z, z)};
    }
    b.center = {(b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2, (b.min.z + b.max.z) / 2};
    double r2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = p[3 * i] - b.center.x, dy = p[3 * i + 1] - b.center.y,
                     dz = p[3 * i + 2] - b.center.z;
        r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
    b.radius = std::sqrt(r2);
    return b;
}

void recompute_normals(Mesh& mesh)
{
    const std::size_t nv = mesh.vertex_count();
    // Accumulate in double: a vertex shared by thousands of small faces
    // would lose digits in float.
    std::vector<double> acc(3 * nv, 0.0);
    const float* p = mesh.positions.data();
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t a = mesh.triangles[3 * t], b = mesh.triangles[3 * t + 1],
                            c = mesh.triangles[3 * t + 2];
        if (a >= nv || b >= nv || c >= nv)
            continue;  // validate() reports these; normals stay defined
        const double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1],
                     uz = p[3 * b + 2] - p[3 * a + 2];
        const double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1],
                     vz = p[3 * c + 2] - p[3 * a + 2];
        // The cross product's length is twice the area: summing it
        // unnormalised is the area weighting.
        const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        for (std::uint32_t v : {a, b, c}) {
            acc[3 * v] += nx;
            acc[3 * v + 1] += ny;
            acc[3 * v + 2] += nz;
        }
    }
    mesh.normals.assign(3 * nv, 0.0f);
    for (std::size_t v = 0; v < nv; ++v) {
        const double len = std::sqrt(acc[3 * v] * acc[3 * v] + acc[3 * v + 1] * acc[3 * v + 1] +
                                     acc[3 * v + 2] * acc[3 * v + 2]);
        if (len > 0 && std::isfinite(len))
            for (int k = 0; k < 3; ++k)
                mesh.normals[3 * v + k] = static_cast<float>(acc[3 * v + k] / len);
    }
}

std::string validate(const Mesh& mesh)
{
    std::ostringstream msg;
    if (mesh.positions.size() % 3 != 0) {
        msg << "positions hold " << mesh.positions.size() << " numbers, not a multiple of 3";
        return msg.str();
    }
    if (mesh.triangles.size() % 3 != 0) {
        msg << "triangles hold " << mesh.triangles.size() << " indices, not a multiple of 3";
        return msg.str();
    }
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
        msg << "there are " << mesh.normals.size() / 3 << " normals for " << mesh.vertex_count()
            << " vertices";
        return msg.str();
    }
    if (mesh.triangle_count() == 0)
        return "the mesh has no triangles";
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        if (!std::isfinite(mesh.positions[i])) {
            msg << "vertex " << i / 3 << " has a non-finite coordinate";
            return msg.str();
        }
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        if (!std::isfinite(mesh.normals[i])) {
            msg << "vertex " << i / 3 << " has a non-finite normal";
            return msg.str();
        }
    const std::size_t nv = mesh.vertex_count();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        if (mesh.triangles[i] >= nv) {
            msg << "triangle " << i / 3 << " uses vertex " << mesh.triangles[i] << " of " << nv;
            return msg.str();
        }
    if (!mesh.parts.empty() && mesh.parts.size() != mesh.triangle_count()) {
        msg << "there are " << mesh.parts.size() << " part ids for " << mesh.triangle_count()
            << " triangles";
        return msg.str();
    }
    return "";
}

}  // namespace lqapp
