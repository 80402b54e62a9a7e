#include "verify/rotate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lqverify {

const char* rotation_path_name(RotationPath path)
{
    switch (path) {
    case RotationPath::BatchDouble: return "lq_batchd_rotate";
    case RotationPath::BatchFloat: return "lq_batchf_rotate";
    case RotationPath::ScalarDouble: return "lq_quatd_rotate";
    case RotationPath::ScalarFloat: return "lq_quatf_rotate";
    case RotationPath::CoreMatrixDouble: return "lq_quatd_to_mat3 + lq_mat3d_mul_vec3";
    case RotationPath::CoreMatrixFloat: return "lq_quatf_to_mat3 + lq_mat3f_mul_vec3";
    case RotationPath::Matrix: return "lq_quatd_to_mat3 + M*v";
    }
    return "unknown path";
}

namespace {

void check_status(lq_status status, const char* what)
{
    if (status != LQ_OK)
        throw std::runtime_error(std::string(what) + " failed with status " + std::to_string(int(status)));
}

std::vector<double> centered_d(const std::vector<float>& p, lq_vec3d c)
{
    std::vector<double> out(p.size());
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
        out[i] = double(p[i]) - c.x;
        out[i + 1] = double(p[i + 1]) - c.y;
        out[i + 2] = double(p[i + 2]) - c.z;
    }
    return out;
}

std::vector<float> uncentered_d(const std::vector<double>& p, lq_vec3d c)
{
    std::vector<float> out(p.size());
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
        out[i] = float(p[i] + c.x);
        out[i + 1] = float(p[i + 1] + c.y);
        out[i + 2] = float(p[i + 2] + c.z);
    }
    return out;
}

std::vector<float> centered_f(const std::vector<float>& p, lq_vec3d c)
{
    const float cx = float(c.x), cy = float(c.y), cz = float(c.z);
    std::vector<float> out(p.size());
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
        out[i] = p[i] - cx;
        out[i + 1] = p[i + 1] - cy;
        out[i + 2] = p[i + 2] - cz;
    }
    return out;
}

void uncenter_f(std::vector<float>& p, lq_vec3d c)
{
    const float cx = float(c.x), cy = float(c.y), cz = float(c.z);
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
        p[i] += cx;
        p[i + 1] += cy;
        p[i + 2] += cz;
    }
}

}  // namespace

std::vector<float> transform_positions(const std::vector<float>& positions, lq_vec3d center, const lq_mat3d& m)
{
    std::vector<double> v = centered_d(positions, center);
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
        const double x = v[i], y = v[i + 1], z = v[i + 2];
        v[i] = m.m[0][0] * x + m.m[0][1] * y + m.m[0][2] * z;
        v[i + 1] = m.m[1][0] * x + m.m[1][1] * y + m.m[1][2] * z;
        v[i + 2] = m.m[2][0] * x + m.m[2][1] * y + m.m[2][2] * z;
    }
    return uncentered_d(v, center);
}

namespace {

// v[i] = f(v[i]) for every x, y, z triple of v, in place.
template <class Vec, class Real, class F> void each_vertex(std::vector<Real>& v, F f)
{
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
        const Vec r = f(Vec{v[i], v[i + 1], v[i + 2]});
        v[i] = r.x;
        v[i + 1] = r.y;
        v[i + 2] = r.z;
    }
}

}  // namespace

std::vector<float> rotate_positions(const std::vector<float>& positions, lq_vec3d center, lq_quatd q,
                                    RotationPath path)
{
    const std::size_t n = positions.size() / 3;
    switch (path) {
    case RotationPath::BatchDouble: {
        std::vector<double> v = centered_d(positions, center);
        check_status(lq_batchd_rotate(q, v.data(), 0, v.data(), 0, n), "lq_batchd_rotate");
        return uncentered_d(v, center);
    }
    case RotationPath::ScalarDouble: {
        std::vector<double> v = centered_d(positions, center);
        each_vertex<lq_vec3d>(v, [&](lq_vec3d p) { return lq_quatd_rotate(q, p); });
        return uncentered_d(v, center);
    }
    case RotationPath::BatchFloat: {
        std::vector<float> v = centered_f(positions, center);
        check_status(lq_batchf_rotate(lq_quatd_to_quatf(q), v.data(), 0, v.data(), 0, n), "lq_batchf_rotate");
        uncenter_f(v, center);
        return v;
    }
    case RotationPath::ScalarFloat: {
        const lq_quatf qf = lq_quatd_to_quatf(q);
        std::vector<float> v = centered_f(positions, center);
        each_vertex<lq_vec3f>(v, [&](lq_vec3f p) { return lq_quatf_rotate(qf, p); });
        uncenter_f(v, center);
        return v;
    }
    case RotationPath::CoreMatrixDouble: {
        const lq_mat3d m = lq_quatd_to_mat3(q);
        std::vector<double> v = centered_d(positions, center);
        each_vertex<lq_vec3d>(v, [&](lq_vec3d p) { return lq_mat3d_mul_vec3(m, p); });
        return uncentered_d(v, center);
    }
    case RotationPath::CoreMatrixFloat: {
        const lq_mat3f m = lq_quatf_to_mat3(lq_quatd_to_quatf(q));
        std::vector<float> v = centered_f(positions, center);
        each_vertex<lq_vec3f>(v, [&](lq_vec3f p) { return lq_mat3f_mul_vec3(m, p); });
        uncenter_f(v, center);
        return v;
    }
    case RotationPath::Matrix:
        return transform_positions(positions, center, lq_quatd_to_mat3(q));
    }
    throw std::invalid_argument("unknown rotation path");
}

double max_abs_difference(const std::vector<float>& a, const std::vector<float>& b)
{
    if (a.size() != b.size())
        return std::numeric_limits<double>::infinity();
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double e = std::fabs(double(a[i]) - double(b[i]));
        if (e > d || std::isnan(e))
            d = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
    }
    return d;
}

}  // namespace lqverify
