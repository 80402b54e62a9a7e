#include "scene_model.h"

#include "common/builtin_meshes.h"
#include "common/mesh_io.h"

#include <algorithm>
#include <cmath>

namespace quatviewer {

lq_quatd SceneModel::orientation(std::size_t view, double t) const
{
    if (view >= schemes.size()) return lq_quatd_identity();
    return lqapp::sample(track, schemes[view], t);
}

lqapp::Mesh load_mesh_source(const std::string& source)
{
    if (lqapp::is_builtin_mesh(source)) return lqapp::builtin_mesh(source);
    lqapp::Mesh mesh = lqapp::load_mesh(source);
    const lqapp::Bounds b = lqapp::bounds_of(mesh);
    const float c[3] = {static_cast<float>(b.center.x), static_cast<float>(b.center.y),
                        static_cast<float>(b.center.z)};
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) mesh.positions[i] -= c[i % 3];
    return mesh;
}

SceneModel scene_from_preset(const lqapp::Preset& preset)
{
    SceneModel model;
    model.mesh_source = preset.mesh;
    model.mesh = lqapp::builtin_mesh(preset.mesh);
    model.track = preset.track;
    model.schemes = preset.schemes;
    return model;
}

std::string validate_model(const SceneModel& model)
{
    std::string problem = lqapp::validate(model.mesh);
    if (!problem.empty()) return "mesh " + model.mesh_source + ": " + problem;
    problem = model.track.validate();
    if (!problem.empty()) return "keyframes: " + problem;
    if (model.schemes.empty()) return "no view: give at least one scheme";
    if (model.schemes.size() > 8) return "too many views (" + std::to_string(model.schemes.size()) + "; at most 8)";
    return "";
}

lq_status rotate_mesh(const lqapp::Mesh& mesh, lq_quatd q, float* positions_out, float* normals_out)
{
    const lq_quatf qf = lq_quatf_normalize(lq_quatd_to_quatf(q));
    const std::size_t n = mesh.vertex_count();
    lq_status s = lq_batchf_rotate(qf, mesh.positions.data(), 0, positions_out, 0, n);
    if (s != LQ_OK) return s;
    if (mesh.normals.size() == mesh.positions.size())
        s = lq_batchf_rotate(qf, mesh.normals.data(), 0, normals_out, 0, n);
    return s;
}

std::size_t default_trail_vertex(const lqapp::Mesh& mesh)
{
    std::size_t best = 0;
    float best_r2 = -1;
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const float* p = &mesh.positions[3 * i];
        const float r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        if (r2 > best_r2) {
            best_r2 = r2;
            best = i;
        }
    }
    return best;
}

std::vector<float> trail_points(const SceneModel& model, std::size_t view, std::size_t vertex, double t,
                                std::size_t samples)
{
    std::vector<float> out;
    if (vertex >= model.mesh.vertex_count() || samples == 0) return out;
    const double t0 = model.start_time();
    const double t1 = std::clamp(t, t0, model.end_time());
    const std::size_t n = t1 > t0 ? samples : 1;
    const lq_vec3f v{model.mesh.positions[3 * vertex], model.mesh.positions[3 * vertex + 1],
                     model.mesh.positions[3 * vertex + 2]};
    out.reserve(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const double ti = n == 1 ? t1 : t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n - 1);
        const lq_quatf q = lq_quatf_normalize(lq_quatd_to_quatf(model.orientation(view, ti)));
        // The mesh's own rotation (lq_batchf_rotate's matrix path), so the
        // trail ends exactly on the drawn vertex.
        const lq_vec3f p = lq_mat3f_mul_vec3(lq_quatf_to_mat3(q), v);
        out.push_back(p.x);
        out.push_back(p.y);
        out.push_back(p.z);
    }
    return out;
}

}  // namespace quatviewer
