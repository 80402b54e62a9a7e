#include "verify/checks.h"

#include "common/presets.h"
#include "common/rotation_input.h"
#include "verify/rotate.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace lqverify {

namespace {

constexpr double kPi = 3.14159265358979323846;

double rad(double degrees) { return degrees * kPi / 180.0; }
double deg(double radians) { return radians * 180.0 / kPi; }

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0)
{
    char text[256];
    std::snprintf(text, sizeof text, format, a, b, c, d);
    return text;
}

std::string euler_label(const char* conv, const double degrees[3])
{
    return std::string("euler:") + conv + ":" + fmt("%.10gdeg,%.10gdeg,%.10gdeg", degrees[0], degrees[1], degrees[2]);
}

Pose rotated(const Verifier& v, const std::string& label, lq_quatd q, RotationPath path = RotationPath::BatchDouble)
{
    return Pose{label, rotate_positions(v.mesh().positions, v.center(), q, path), nullptr};
}

// Uniformly distributed random rotations (Shoemake 1992, "Uniform random
// rotations", Graphics Gems III), from a portable engine and a portable
// mapping to [0, 1), so the rotations are the same with every C++ library.
std::vector<lq_quatd> random_rotations(std::size_t n, unsigned long long seed)
{
    std::mt19937_64 engine(seed);
    auto uniform = [&engine] { return double(engine() >> 11) * 0x1.0p-53; };
    std::vector<lq_quatd> out;
    for (std::size_t i = 0; i < n; ++i) {
        const double u1 = uniform(), u2 = uniform(), u3 = uniform();
        const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
        lq_quatd q = lq_quatd_make(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3),
                                   b * std::cos(2 * kPi * u3));
        q = lq_quatd_normalize(q);
        if (q.w < 0)
            q = lq_quatd_neg(q);
        out.push_back(q);
    }
    return out;
}

std::string name_n(const std::string& base, std::size_t n) { return base + "-" + std::to_string(n); }

Comparison run(Verifier& v, const std::string& name, const Pose& a, const Pose& b, Verdict expected)
{
    return v.compare(name, a, b, expected, name);
}

// ---- six-triples ----------------------------------------------------------

CheckResult six_triples(Verifier& v)
{
    // The triples of libquat/examples/paper_tour.c (paper §3.3): every
    // (α, β, γ) in [−180°, 180°] that turns the book 180° about z.
    static const double triples[6][3] = {{0, 0, 180},    {0, 0, -180},   {180, 180, 0},
                                         {180, -180, 0}, {-180, 180, 0}, {-180, -180, 0}};
    CheckResult r{"six-triples", {}, {}, {}};
    const lq_quatd qz = lq_quatd_from_axis_angle(lq_vec3d{0, 0, 1}, kPi);
    const Pose reference = rotated(v, "axis:0,0,1,180deg", qz);
    double max_angle = 0;
    for (std::size_t i = 0; i < 6; ++i) {
        const double a[3] = {rad(triples[i][0]), rad(triples[i][1]), rad(triples[i][2])};
        const lq_quatd q = lq_quatd_from_euler(a, LQ_EULER_EXTRINSIC_XYZ);
        max_angle = std::fmax(max_angle, lq_quatd_angular_distance(q, qz));
        r.comparisons.push_back(
            run(v, name_n(r.name, i + 1), rotated(v, euler_label("xyz", triples[i]), q), reference, Verdict::Equal));
    }
    r.notes.push_back(fmt("largest angle between a triple and 180 deg about z: %.3g rad", max_angle));
    return r;
}

// ---- quat-vs-matrix -------------------------------------------------------

CheckResult quat_vs_matrix(Verifier& v)
{
    CheckResult r{"quat-vs-matrix", {}, {}, {}};
    const std::vector<lq_quatd> qs = random_rotations(6, kCheckSeed);
    double max_vertex = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const std::string label = lqapp::format_rotation(qs[i]);
        Pose a = rotated(v, label + " by lq_batchd_rotate", qs[i], RotationPath::BatchDouble);
        Pose b = rotated(v, label + " by lq_quatd_to_mat3 + M*v", qs[i], RotationPath::Matrix);
        max_vertex = std::fmax(max_vertex, max_abs_difference(a.positions, b.positions));
        r.comparisons.push_back(run(v, name_n(r.name, i + 1), a, b, Verdict::Equal));
    }
    r.notes.push_back(fmt("seed %.0f; largest vertex coordinate difference between the paths: %.3g",
                          double(kCheckSeed), max_vertex));
    return r;
}

// ---- q-vs-minus-q ---------------------------------------------------------

CheckResult q_vs_minus_q(Verifier& v)
{
    CheckResult r{"q-vs-minus-q", {}, {}, {}};
    std::vector<lq_quatd> qs = random_rotations(4, kCheckSeed + 1);
    qs.push_back(lq_quatd_make(0, 0, 0, 1));  // the book's half-turn: w = 0 on both sides
    double max_vertex = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const lq_quatd nq = lq_quatd_neg(qs[i]);
        Pose a = rotated(v, lqapp::format_rotation(qs[i]), qs[i]);
        // format_rotation keeps the sign, so the label shows −q as it is.
        Pose b = rotated(v, lqapp::format_rotation(nq), nq);
        max_vertex = std::fmax(max_vertex, max_abs_difference(a.positions, b.positions));
        r.comparisons.push_back(run(v, name_n(r.name, i + 1), a, b, Verdict::Equal));
    }
    r.notes.push_back(fmt("largest vertex coordinate difference between q and -q: %.3g", max_vertex));
    return r;
}

// ---- paper-matrices -------------------------------------------------------

lq_mat3d mat_mul(const lq_mat3d& a, const lq_mat3d& b)
{
    lq_mat3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    return m;
}

lq_mat3d transpose(const lq_mat3d& a)
{
    lq_mat3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m.m[i][j] = a.m[j][i];
    return m;
}

// The paper's axis matrices exactly as printed (DESIGN.md §3.6).
lq_mat3d paper_rx(double a)
{
    const double c = std::cos(a), s = std::sin(a);
    return lq_mat3d{{{1, 0, 0}, {0, c, s}, {0, -s, c}}};
}
lq_mat3d paper_ry(double b)
{
    const double c = std::cos(b), s = std::sin(b);
    return lq_mat3d{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}
lq_mat3d paper_rz(double g)
{
    const double c = std::cos(g), s = std::sin(g);
    return lq_mat3d{{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}};
}

CheckResult paper_matrices(Verifier& v)
{
    CheckResult r{"paper-matrices", {}, {}, {}};
    std::vector<std::array<double, 3>> triples = {{30, 20, 40}, {-70, 50, 120}, {90, 45, -60}, {10, 89, 10}};
    // Two more, seeded, whole degrees in [−180°, 180°] (so the labels are exact).
    std::mt19937_64 engine(kCheckSeed + 2);
    for (int i = 0; i < 2; ++i) {
        std::array<double, 3> t;
        for (double& x : t)
            x = std::round(-180.0 + 360.0 * double(engine() >> 11) * 0x1.0p-53);
        triples.push_back(t);
    }
    std::size_t n = 0;
    for (const auto& t : triples) {
        const double a = rad(t[0]), b = rad(t[1]), g = rad(t[2]);
        // The paper multiplies row vectors, v' = v·Rx(α)·Ry(β)·Rz(γ); on
        // column vectors that is the transpose of the product.
        const lq_mat3d paper = transpose(mat_mul(mat_mul(paper_rx(a), paper_ry(b)), paper_rz(g)));
        const std::string paper_label = fmt("paper R(%.10gdeg,%.10gdeg,%.10gdeg) as printed", t[0], t[1], t[2]);
        const Pose pa{paper_label, transform_positions(v.mesh().positions, v.center(), paper), nullptr};
        const double mapped[3] = {t[0], -t[1], t[2]};
        const double e[3] = {a, -b, g};
        const Pose pb = rotated(v, euler_label("xyz", mapped), lq_quatd_from_euler(e, LQ_EULER_EXTRINSIC_XYZ));
        r.comparisons.push_back(run(v, name_n(r.name, ++n), pa, pb, Verdict::Equal));
        if (n == 1) {
            // Reading the paper's β as libquat's β is wrong: this must differ.
            const double naive[3] = {a, b, g};
            const Pose pc =
                rotated(v, euler_label("xyz", t.data()), lq_quatd_from_euler(naive, LQ_EULER_EXTRINSIC_XYZ));
            r.comparisons.push_back(run(v, r.name + "-naive-sign", pa, pc, Verdict::Different));
        }
    }
    r.notes.push_back("the paper's R(alpha, beta, gamma) is libquat's extrinsic xyz with (alpha, -beta, gamma)");
    return r;
}

// ---- slerp-vs-euler -------------------------------------------------------

CheckResult slerp_vs_euler(Verifier& v)
{
    CheckResult r{"slerp-vs-euler", {}, {}, {}};
    const lqapp::Preset& preset = lqapp::preset("book");
    const lqapp::Track& track = preset.track;
    const std::string problem = track.validate();
    if (!problem.empty()) {
        r.failures.push_back("the book preset track is not usable: " + problem);
        return r;
    }
    lqapp::SchemeSpec slerp{lqapp::Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ};
    lqapp::SchemeSpec euler{lqapp::Scheme::EulerLerp, LQ_EULER_INTRINSIC_XYZ};
    for (const lqapp::SchemeSpec& s : preset.schemes)
        if (s.scheme == lqapp::Scheme::EulerLerp) {
            euler = s;
            break;
        }
    const std::string euler_name = lqapp::scheme_label(euler);
    auto poses_at = [&](double t, Pose& a, Pose& b) {
        const lq_quatd qa = lqapp::sample(track, slerp, t), qb = lqapp::sample(track, euler, t);
        a = rotated(v, fmt("SLERP at t = %.6g s: ", t) + lqapp::format_rotation(qa), qa);
        b = rotated(v, euler_name + fmt(" at t = %.6g s: ", t) + lqapp::format_rotation(qb), qb);
        return lq_quatd_angular_distance(qa, qb);
    };
    double key_max = 0;
    for (std::size_t k = 0; k < track.keys.size(); ++k) {
        Pose a, b;
        key_max = std::fmax(key_max, poses_at(track.keys[k].time, a, b));
        r.comparisons.push_back(run(v, name_n(r.name + "-key", k), a, b, Verdict::Equal));
    }
    r.notes.push_back("largest angle between SLERP and " + euler_name + fmt(" at the keys: %.3g deg", deg(key_max)));
    double overall = 0;
    for (std::size_t k = 0; k + 1 < track.keys.size(); ++k) {
        // The widest point of the segment, on a fine grid of interior times.
        const double t0 = track.keys[k].time, t1 = track.keys[k + 1].time;
        double best_t = 0.5 * (t0 + t1), best = -1;
        for (int s = 1; s < 64; ++s) {
            const double t = t0 + (t1 - t0) * s / 64.0;
            const double d = lq_quatd_angular_distance(lqapp::sample(track, slerp, t), lqapp::sample(track, euler, t));
            if (d > best) {
                best = d;
                best_t = t;
            }
        }
        overall = std::fmax(overall, best);
        if (deg(best) < 0.1) {
            // One axis turning alone: both schemes follow the same path.
            r.notes.push_back(fmt("segment %.0f (t = %.6g .. %.6g s): the schemes agree within %.3g deg, "
                                  "not compared as different",
                                  double(k), t0, t1, deg(best)));
            continue;
        }
        Pose a, b;
        poses_at(best_t, a, b);
        Comparison c = run(v, name_n(r.name + "-segment", k), a, b, Verdict::Different);
        r.notes.push_back(fmt("segment %.0f: widest at t = %.6g s, %.4g deg apart", double(k), best_t, deg(best)) +
                          ", " + std::to_string(c.stats.mismatches()) + " of " + std::to_string(c.stats.rays) +
                          " rays differ");
        r.comparisons.push_back(std::move(c));
    }
    r.notes.push_back(fmt("largest angle between SLERP and Euler lerp between the keys: %.4g deg", deg(overall)));
    return r;
}

// ---- simd-vs-scalar -------------------------------------------------------

// Puts the ISA that was active back however the check ends.
class IsaRestore {
public:
    IsaRestore() : saved_(lq_isa_active()) {}
    ~IsaRestore() { lq_isa_force(saved_); }
    IsaRestore(const IsaRestore&) = delete;
    IsaRestore& operator=(const IsaRestore&) = delete;

private:
    lq_isa saved_;
};

CheckResult simd_vs_scalar(Verifier& v)
{
    CheckResult r{"simd-vs-scalar", {}, {}, {}};
    IsaRestore restore;
    const lq_quatd q = random_rotations(1, kCheckSeed + 3).front();
    // The batch rotate is the scalar core's matrix path (batch.h).
    const Pose scalar_f = rotated(v, "lq_quatf_to_mat3 + lq_mat3f_mul_vec3 (scalar core)", q,
                                  RotationPath::CoreMatrixFloat);
    const Pose scalar_d = rotated(v, "lq_quatd_to_mat3 + lq_mat3d_mul_vec3 (scalar core)", q,
                                  RotationPath::CoreMatrixDouble);
    const unsigned supported = lq_isa_supported();
    for (int i = 0; i < LQ_ISA_COUNT; ++i) {
        const lq_isa isa = lq_isa(i);
        if (!(supported & (1u << i)))
            continue;
        const std::string name = lq_isa_name(isa);
        if (lq_isa_force(isa) != LQ_OK || lq_isa_active() != isa) {
            r.failures.push_back("lq_isa_force(" + name + ") did not make the supported ISA active");
            continue;
        }
        Pose bf = rotated(v, "lq_batchf_rotate under " + name, q, RotationPath::BatchFloat);
        Pose bd = rotated(v, "lq_batchd_rotate under " + name, q, RotationPath::BatchDouble);
        r.notes.push_back(name + fmt(": largest vertex difference to the scalar core %.3g (float), %.3g (double)",
                                     max_abs_difference(bf.positions, scalar_f.positions),
                                     max_abs_difference(bd.positions, scalar_d.positions)));
        r.comparisons.push_back(run(v, r.name + "-" + name + "-float", bf, scalar_f, Verdict::Equal));
        r.comparisons.push_back(run(v, r.name + "-" + name + "-double", bd, scalar_d, Verdict::Equal));
    }
    return r;
}

// ---- sensitivity ----------------------------------------------------------

CheckResult sensitivity(Verifier& v)
{
    CheckResult r{"sensitivity", {}, {}, {}};
    const lqapp::Mesh& mesh = v.mesh();
    const lq_vec3d c = v.center();

    // The vertex farthest from the centre (a corner, on the silhouette of
    // several views) moved outwards by 1% of the radius.
    std::size_t far = 0;
    double far_d2 = -1;
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const double dx = mesh.positions[3 * i] - c.x, dy = mesh.positions[3 * i + 1] - c.y,
                     dz = mesh.positions[3 * i + 2] - c.z;
        if (dx * dx + dy * dy + dz * dz > far_d2) {
            far_d2 = dx * dx + dy * dy + dz * dz;
            far = i;
        }
    }
    const double shift = 0.01 * v.radius();
    const double len = std::sqrt(far_d2);
    Pose moved{"identity, vertex " + std::to_string(far) + fmt(" moved by %.3g", shift), mesh.positions, nullptr};
    for (int k = 0; k < 3; ++k)
        moved.positions[3 * far + k] =
            float(mesh.positions[3 * far + k] + shift * (mesh.positions[3 * far + k] - (&c.x)[k]) / len);
    // The corner pokes 1% out of the grid's sphere; the faces around it
    // tilt inside it, which is what the rays see.
    Pose original = rotated(v, "identity", lq_quatd_identity());
    r.comparisons.push_back(run(v, r.name + "-moved-vertex", original, moved, Verdict::Different));

    const lq_vec3d axis{1, 2, 3};
    r.comparisons.push_back(run(v, r.name + "-off-by-0.01deg",
                                rotated(v, "axis:1,2,3,40deg", lq_quatd_from_axis_angle(axis, rad(40))),
                                rotated(v, "axis:1,2,3,40.01deg", lq_quatd_from_axis_angle(axis, rad(40.01))),
                                Verdict::Different));

    const double t[3] = {30, 20, 40};
    const double e[3] = {rad(30), rad(20), rad(40)};
    r.comparisons.push_back(run(v, r.name + "-xyz-vs-XYZ",
                                rotated(v, euler_label("xyz", t), lq_quatd_from_euler(e, LQ_EULER_EXTRINSIC_XYZ)),
                                rotated(v, euler_label("XYZ", t), lq_quatd_from_euler(e, LQ_EULER_INTRINSIC_XYZ)),
                                Verdict::Different));
    return r;
}

}  // namespace

const std::vector<CheckInfo>& check_list()
{
    static const std::vector<CheckInfo> list = {
        {"six-triples", "the book's six Euler triples (xyz) are one orientation: 180 deg about z", six_triples},
        {"quat-vs-matrix", "rotating by the quaternion equals rotating by its matrix", quat_vs_matrix},
        {"q-vs-minus-q", "q and -q give the same geometry", q_vs_minus_q},
        {"paper-matrices", "the paper's printed Rx Ry Rz equal libquat's from_euler (xyz, alpha, -beta, gamma)",
         paper_matrices},
        {"slerp-vs-euler", "SLERP and Euler lerp agree at the keys of the book preset and differ between",
         slerp_vs_euler},
        {"simd-vs-scalar", "every supported ISA's batch rotate equals the scalar core", simd_vs_scalar},
        {"sensitivity", "a moved vertex, 0.01 deg and xyz vs XYZ are all seen as different", sensitivity},
    };
    return list;
}

const CheckInfo* find_check(const std::string& name)
{
    for (const CheckInfo& c : check_list())
        if (c.name == name)
            return &c;
    return nullptr;
}

}  // namespace lqverify
