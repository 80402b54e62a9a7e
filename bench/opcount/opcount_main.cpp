// opcount_main.cpp — lq_opcount: the paper's two operation-count tables
// (Miller 2006, §3.5), reproduced by counting the additions and
// multiplications libquat's scalar core executes (counted_core.cpp
// compiles the real bodies over a counting number type).
//
// Each way of rotating n vectors is run for several n and the counts are
// fitted as a + b·n (and the fit checked at every n). Before counting,
// the counted build is checked bit for bit against the library's double
// functions, so the counts belong to the code the library runs.
#include "counted_core.h"

#include <libquat/libquat.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace lqcount;

namespace {

// ---- inputs ------------------------------------------------------------

const lq_quatd kQ = lq_quatd_normalize(lq_quatd_make(0.8, -0.3, 0.4, 0.2));
const lq_quatd kP = lq_quatd_normalize(lq_quatd_make(-0.1, 0.7, 0.2, -0.6));

CQuat cq(lq_quatd q) { return {q.w, q.x, q.y, q.z}; }
CMat3 cm(const lq_mat3d &m)
{
    CMat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = m.m[i][j];
    return r;
}

std::vector<lq_vec3d> vectors(std::size_t n)
{
    std::vector<lq_vec3d> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        double a = 0.37 * double(i) + 0.1;
        v[i] = {std::cos(a), std::sin(1.3 * a), 0.5 - std::cos(0.7 * a)};
    }
    return v;
}

bool same_bits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same(const CVec3 &c, const lq_vec3d &v)
{
    return same_bits(c.x.v, v.x) && same_bits(c.y.v, v.y) && same_bits(c.z.v, v.z);
}

// ---- the counted build is the library -----------------------------------

int check_bit_identity()
{
    int bad = 0, checked = 0;
    std::vector<lq_vec3d> vs = vectors(64);
    lq_quatd qs[] = {kQ, kP, lq_quatd_make(2.0, 1.0, -3.0, 0.5) /* non-unit */};
    for (const lq_quatd &q : qs) {
        CMat3 cmat = cq_quat_to_mat3(cq(q));
        lq_mat3d lmat = lq_quatd_to_mat3(q);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j, ++checked)
                bad += !same_bits(cmat.m[i][j].v, lmat.m[i][j]);
        CQuat cprod = cq_quat_mul(cq(q), cq(kP));
        lq_quatd lprod = lq_quatd_mul(q, kP);
        bad += !same_bits(cprod.w.v, lprod.w) + !same_bits(cprod.x.v, lprod.x) + !same_bits(cprod.y.v, lprod.y) +
               !same_bits(cprod.z.v, lprod.z);
        checked += 4;
        CMat3 cmm = cq_mat3_mul(cmat, cm(lq_quatd_to_mat3(kP)));
        lq_mat3d lmm = lq_mat3d_mul(lmat, lq_quatd_to_mat3(kP));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j, ++checked)
                bad += !same_bits(cmm.m[i][j].v, lmm.m[i][j]);
        for (const lq_vec3d &v : vs) {
            CVec3 cv = {v.x, v.y, v.z};
            bad += !same(cq_quat_rotate(cq(q), cv), lq_quatd_rotate(q, v));
            bad += !same(cq_quat_rotate_sandwich(cq(q), cv), lq_quatd_rotate_sandwich(q, v));
            bad += !same(cq_mat3_mul_vec3(cmat, cv), lq_mat3d_mul_vec3(lmat, v));
            checked += 3;
        }
    }
    g_tally = Tally();
    std::printf("Counted build vs libquat (double): %d of %d results differ in any bit%s\n", bad, checked,
                bad ? "  <-- the counts below may not be the library's" : " (the counted code is the library's)");
    return bad;
}

// ---- counting ----------------------------------------------------------

Tally count(const std::function<void()> &f)
{
    g_tally = Tally();
    f();
    Tally t = g_tally;
    g_tally = Tally();
    return t;
}

// A count as a + b·n, fitted from n = 1 and n = 2 and checked at the
// other sizes (a non-linear count is reported, not hidden).
struct Linear {
    long long a_add, b_add, a_mul, b_mul, a_div, b_div, a_sqrt, b_sqrt, a_cmp, b_cmp;
    bool linear;
};

Linear fit(const std::function<Tally(std::size_t)> &run)
{
    const std::size_t sizes[] = {1, 2, 10, 1000};
    Tally t[4];
    for (int i = 0; i < 4; ++i)
        t[i] = run(sizes[i]);
    auto line = [&](unsigned long long Tally::*f, long long &a, long long &b) {
        b = (long long)(t[1].*f) - (long long)(t[0].*f);
        a = (long long)(t[0].*f) - b;
        bool ok = true;
        for (int i = 2; i < 4; ++i)
            ok = ok && (long long)(t[i].*f) == a + b * (long long)sizes[i];
        return ok;
    };
    Linear l{};
    bool ok = line(&Tally::add, l.a_add, l.b_add);
    ok = line(&Tally::mul, l.a_mul, l.b_mul) && ok;
    ok = line(&Tally::div, l.a_div, l.b_div) && ok;
    ok = line(&Tally::sqrt, l.a_sqrt, l.b_sqrt) && ok;
    ok = line(&Tally::cmp, l.a_cmp, l.b_cmp) && ok;
    l.linear = ok;
    return l;
}

std::string affine(long long a, long long b)
{
    if (b == 0)
        return std::to_string(a);
    std::string s = b == 1 ? "n" : std::to_string(b) + "n";
    return a == 0 ? s : std::to_string(a) + " + " + s;
}

// Against the paper's a' + b'·n: "matches", "BEATS ..." or "exceeds ...".
std::string verdict(long long a, long long b, long long pa, long long pb)
{
    if (a == pa && b == pb)
        return "matches";
    if (b == pb)
        return a < pa ? "BEATS it by " + std::to_string(pa - a) : "exceeds by " + std::to_string(a - pa);
    return b < pb ? "BEATS it per vector" : "exceeds per vector";
}

// s padded with spaces to `width` characters (UTF-8 aware: "→", "—").
std::string pad(const std::string &s, std::size_t width)
{
    std::size_t chars = 0;
    for (unsigned char c : s)
        chars += (c & 0xC0) != 0x80;
    return s + std::string(chars < width ? width - chars : 0, ' ');
}

const std::size_t kWidths[] = {45, 10, 10, 10, 10, 32};

void rule()
{
    std::string line = "|";
    for (std::size_t w : kWidths)
        line += std::string(w + 2, '-') + "|";
    std::printf("%s\n", line.c_str());
}

void cells(const std::string (&c)[6], const std::string &tail)
{
    std::string line = "|";
    for (int i = 0; i < 6; ++i)
        line += " " + pad(c[i], kWidths[i]) + " |";
    std::printf("%s%s\n", line.c_str(), tail.c_str());
}

void header()
{
    cells({"method (libquat function)", "additions", "paper", "multiplies", "paper", "against the paper"},
          " other operations");
    rule();
}

void row(const char *what, const Linear &l, long long pa_add, long long pb_add, long long pa_mul, long long pb_mul,
         bool has_paper)
{
    std::string extra;
    if (l.a_div || l.b_div)
        extra += " div " + affine(l.a_div, l.b_div);
    if (l.a_sqrt || l.b_sqrt)
        extra += " sqrt " + affine(l.a_sqrt, l.b_sqrt);
    if (l.a_cmp || l.b_cmp)
        extra += " cmp " + affine(l.a_cmp, l.b_cmp);
    if (!l.linear)
        extra += " (NOT linear in n: fitted from n = 1, 2)";
    std::string v = "—";
    if (has_paper) {
        std::string va = verdict(l.a_add, l.b_add, pa_add, pb_add), vm = verdict(l.a_mul, l.b_mul, pa_mul, pb_mul);
        v = va == vm ? va : "+ " + va + ", × " + vm;
    }
    cells({what, affine(l.a_add, l.b_add), has_paper ? affine(pa_add, pb_add) : "—", affine(l.a_mul, l.b_mul),
           has_paper ? affine(pa_mul, pb_mul) : "—", v},
          extra);
}

} // namespace

int main()
{
    std::printf("Operation counts (Miller 2006, §3.5), counted in libquat's scalar core\n");
    std::printf("(the core bodies compiled over a counting number type; negation not counted;\n");
    std::printf(" divisions, square roots and comparisons listed apart, the paper has none).\n\n");
    int bad = check_bit_identity();
    std::printf("\n");

    const CQuat q = cq(kQ);
    const CMat3 given = cm(lq_quatd_to_mat3(kQ)); // a matrix the caller already has
    auto vs_for = [](std::size_t n) {
        std::vector<CVec3> out;
        for (const lq_vec3d &v : vectors(n))
            out.push_back({v.x, v.y, v.z});
        return out;
    };
    volatile double sink = 0; // keeps the results observable

    Linear by_matrix = fit([&](std::size_t n) {
        std::vector<CVec3> vs = vs_for(n);
        return count([&] {
            for (const CVec3 &v : vs)
                sink = sink + double(cq_mat3_mul_vec3(given, v).x);
        });
    });
    Linear convert_first = fit([&](std::size_t n) {
        std::vector<CVec3> vs = vs_for(n);
        return count([&] {
            CMat3 m = cq_quat_to_mat3(q);
            for (const CVec3 &v : vs)
                sink = sink + double(cq_mat3_mul_vec3(m, v).x);
        });
    });
    Linear direct = fit([&](std::size_t n) {
        std::vector<CVec3> vs = vs_for(n);
        return count([&] {
            for (const CVec3 &v : vs)
                sink = sink + double(cq_quat_rotate(q, v).x);
        });
    });
    Linear sandwich = fit([&](std::size_t n) {
        std::vector<CVec3> vs = vs_for(n);
        return count([&] {
            for (const CVec3 &v : vs)
                sink = sink + double(cq_quat_rotate_sandwich(q, v).x);
        });
    });
    const CMat3 mb = cm(lq_quatd_to_mat3(kP));
    const CQuat p = cq(kP);
    Linear compose_matrix = fit([&](std::size_t n) {
        return count([&] {
            for (std::size_t i = 0; i < n; ++i)
                sink = sink + double(cq_mat3_mul(given, mb).m[0][0]);
        });
    });
    Linear compose_quat = fit([&](std::size_t n) {
        return count([&] {
            for (std::size_t i = 0; i < n; ++i)
                sink = sink + double(cq_quat_mul(q, p).w);
        });
    });

    std::printf("Rotating n vectors\n");
    header();
    row("with rotation matrix (lq_mat3d_mul_vec3)", by_matrix, 0, 6, 0, 9, true);
    row("quaternion → matrix first (lq_quatd_to_mat3)", convert_first, 12, 6, 12, 9, true);
    row("quaternion directly (lq_quatd_rotate)", direct, 0, 0, 0, 0, false);
    row("sandwich q v q⁻¹ (lq_quatd_rotate_sandwich)", sandwich, 0, 0, 0, 0, false);
    std::printf("  The conversion costs more than the paper's 12 + 12: libquat's to_mat3 accepts a non-unit q\n"
                "  (scale s = 2/|q|²: a norm, a division and finiteness checks more) and forms s·x·x as two\n"
                "  products where the paper's unit formula doubles x, y, z once (9 products after 3).\n"
                "  Direct rotation is v + w t + u × t with t = 2 (u × v); the sandwich is two Hamilton\n"
                "  products and an inverse per vector.\n");
    {
        // Where rotating directly stops paying against converting first:
        // total +, × and ÷, measured and as the paper counts conversion.
        const long long d = direct.b_add + direct.b_mul;
        const long long ca = convert_first.a_add + convert_first.a_mul + convert_first.a_div;
        const long long cb = convert_first.b_add + convert_first.b_mul;
        long long last = 0, last_paper = 0;
        for (long long n = 1; n < 1000; ++n) {
            if (d * n < ca + cb * n)
                last = n;
            if (d * n < 24 + 15 * n)
                last_paper = n;
        }
        std::printf("  Rotating directly (lq_quatd_rotate, %lld operations per vector) BEATS converting first\n"
                    "  for n <= %lld vectors against libquat's conversion and n <= %lld against the paper's\n"
                    "  (12 + 6n, 12 + 9n); for more vectors, converting once needs fewer operations, and\n"
                    "  rotating an array by one q (lq_batch?_rotate) converts once.\n\n",
                    d, last, last_paper);
    }
    std::printf("Composing two rotations\n");
    header();
    // Per composition: the fit's b term (n compositions).
    Linear cm1 = compose_matrix, cq1 = compose_quat;
    cm1.a_add = cm1.b_add, cm1.a_mul = cm1.b_mul, cm1.b_add = cm1.b_mul = 0;
    cq1.a_add = cq1.b_add, cq1.a_mul = cq1.b_mul, cq1.b_add = cq1.b_mul = 0;
    row("rotation matrix (lq_mat3d_mul)", cm1, 18, 0, 27, 0, true);
    row("quaternion (lq_quatd_mul)", cq1, 12, 0, 16, 0, true);
    (void)sink;
    return bad ? 1 : 0;
}
