// Every named check passes on the book at resolution 64, and each reports
// what it claims; the verifier refuses degenerate meshes.
#include "verify/checks.h"

#include "common/builtin_meshes.h"

#include <gtest/gtest.h>

#include <set>

namespace {

using namespace lqverify;

VerifyOptions small()
{
    VerifyOptions o;
    o.resolution = 64;
    return o;
}

Verifier& book_verifier()
{
    static Verifier v(lqapp::builtin_mesh("book"), small());
    return v;
}

std::string describe(const CheckResult& r)
{
    std::string s;
    for (const Comparison& c : r.comparisons)
        s += c.name + ": " + verdict_name(c.verdict) + " (expected " + verdict_name(c.expected) + "), mismatches " +
             std::to_string(c.stats.hit_miss) + "/" + std::to_string(c.stats.primitive) + "/" +
             std::to_string(c.stats.distance) + "\n";
    for (const std::string& n : r.notes)
        s += "note: " + n + "\n";
    return s;
}

TEST(Checks, TheListIsComplete)
{
    std::set<std::string> names;
    for (const CheckInfo& c : check_list()) {
        names.insert(c.name);
        EXPECT_FALSE(c.summary.empty());
        EXPECT_EQ(find_check(c.name), &c);
    }
    EXPECT_EQ(names, (std::set<std::string>{"six-triples", "quat-vs-matrix", "q-vs-minus-q", "paper-matrices",
                                            "slerp-vs-euler", "simd-vs-scalar", "sensitivity"}));
    EXPECT_EQ(find_check("no-such-check"), nullptr);
}

TEST(Checks, PassedNeedsComparisonsAllAsExpectedAndNoFailures)
{
    CheckResult r{"hand-made", {}, {}, {}};
    EXPECT_FALSE(r.passed());  // nothing compared proves nothing
    Comparison ok;
    ok.verdict = ok.expected = Verdict::Different;
    r.comparisons.push_back(ok);
    EXPECT_TRUE(r.passed());
    r.failures.push_back("lq_isa_force did not activate it");
    EXPECT_FALSE(r.passed());
    r.failures.clear();
    Comparison bad;
    bad.verdict = Verdict::Equal;
    bad.expected = Verdict::Different;
    r.comparisons.push_back(bad);
    EXPECT_FALSE(r.passed());
}

class EachCheck : public ::testing::TestWithParam<std::string> {};

TEST_P(EachCheck, Passes)
{
    const CheckInfo* info = find_check(GetParam());
    ASSERT_NE(info, nullptr);
    const CheckResult r = info->run(book_verifier());
    EXPECT_EQ(r.name, GetParam());
    EXPECT_TRUE(r.passed()) << describe(r);
    std::set<std::string> names;
    for (const Comparison& c : r.comparisons) {
        EXPECT_TRUE(names.insert(c.name).second) << "duplicate comparison name " << c.name;
        EXPECT_EQ(c.stats.rays, 6u * 64 * 64);
        EXPECT_GT(c.stats.hits_a, 1000u);
    }
}

INSTANTIATE_TEST_SUITE_P(Named, EachCheck,
                         ::testing::Values("six-triples", "quat-vs-matrix", "q-vs-minus-q", "paper-matrices",
                                           "slerp-vs-euler", "simd-vs-scalar", "sensitivity"),
                         [](const auto& info) {
                             std::string s = info.param;
                             for (char& ch : s)
                                 if (ch == '-')
                                     ch = '_';
                             return s;
                         });

TEST(Checks, SixTriplesComparesSixTriples)
{
    const CheckResult r = find_check("six-triples")->run(book_verifier());
    ASSERT_EQ(r.comparisons.size(), 6u);
    for (const Comparison& c : r.comparisons) {
        EXPECT_EQ(c.expected, Verdict::Equal);
        EXPECT_EQ(c.stats.max_distance_difference, c.stats.max_distance_difference);  // not NaN
        EXPECT_LT(c.stats.max_distance_difference, 1e-5);
    }
}

TEST(Checks, PaperMatricesIncludesTheNaiveSignAsDifferent)
{
    const CheckResult r = find_check("paper-matrices")->run(book_verifier());
    std::size_t different = 0;
    for (const Comparison& c : r.comparisons)
        different += c.expected == Verdict::Different;
    EXPECT_EQ(different, 1u);
}

TEST(Checks, SlerpVsEulerHasEqualKeysAndDifferentSegments)
{
    const CheckResult r = find_check("slerp-vs-euler")->run(book_verifier());
    std::size_t keys = 0, segments = 0;
    for (const Comparison& c : r.comparisons) {
        if (c.name.find("-key-") != std::string::npos) {
            ++keys;
            EXPECT_EQ(c.verdict, Verdict::Equal) << c.name;
        } else {
            ++segments;
            EXPECT_EQ(c.verdict, Verdict::Different) << c.name;
            EXPECT_GT(c.stats.mismatches(), 0u);
        }
    }
    EXPECT_GE(keys, 2u);
    EXPECT_GE(segments, 1u) << describe(r);
}

TEST(Checks, SimdVsScalarCoversEveryIsaAndRestoresTheActiveOne)
{
    const lq_isa before = lq_isa_active();
    const CheckResult r = find_check("simd-vs-scalar")->run(book_verifier());
    EXPECT_EQ(lq_isa_active(), before);
    unsigned isas = 0;
    for (unsigned bits = lq_isa_supported(); bits; bits &= bits - 1)
        ++isas;
    EXPECT_EQ(r.comparisons.size(), 2u * isas);
}

TEST(Checks, SensitivityCasesAreAllDifferent)
{
    const CheckResult r = find_check("sensitivity")->run(book_verifier());
    ASSERT_EQ(r.comparisons.size(), 3u);
    for (const Comparison& c : r.comparisons) {
        EXPECT_EQ(c.verdict, Verdict::Different) << c.name;
        EXPECT_GT(c.stats.mismatches(), 0u) << c.name;
    }
}

TEST(Verifier, RefusesDegenerateMeshes)
{
    lqapp::Mesh point;
    point.name = "point";
    point.positions = {1, 1, 1, 1, 1, 1, 1, 1, 1};
    point.triangles = {0, 1, 2};
    EXPECT_THROW(Verifier(point, small()), std::invalid_argument);  // zero extent

    lqapp::Mesh broken = point;
    broken.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    broken.triangles = {0, 1, 7};
    EXPECT_THROW(Verifier(broken, small()), std::invalid_argument);

    lqapp::Mesh empty;
    EXPECT_THROW(Verifier(empty, small()), std::invalid_argument);

    VerifyOptions bad = small();
    bad.tolerance = -1;
    EXPECT_THROW(Verifier(lqapp::builtin_mesh("book"), bad), std::invalid_argument);
}

}  // namespace
