// test_isa_env.cpp — LIBQUAT_ISA, read once when the library resolves its
// ISA: runs the helper isa_report under several values and checks what it
// reports. Unknown or unsupported names select scalar, silently.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "simd_support.h"

#ifndef LQ_ISA_REPORT
#  error "LQ_ISA_REPORT (path of the helper) is set by tests/simd/CMakeLists.txt"
#endif
// A cross build's emulator command (quoted words and a trailing space).
#ifndef LQ_ISA_REPORT_RUNNER
#  define LQ_ISA_REPORT_RUNNER ""
#endif

namespace {

struct Report {
    std::string active;
    unsigned supported = 0;
    std::string raw;
};

Report run_with(const char *value)
{
    std::string cmd = value ? std::string("LIBQUAT_ISA='") + value + "' " : std::string("env -u LIBQUAT_ISA ");
    cmd += std::string(LQ_ISA_REPORT_RUNNER) + "'" + LQ_ISA_REPORT + "' 2>&1";
    Report r;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p)
        return r;
    char buf[256];
    while (std::fgets(buf, sizeof buf, p))
        r.raw += buf;
    int rc = pclose(p);
    EXPECT_EQ(rc, 0) << cmd;
    char name[32] = {0};
    if (std::sscanf(r.raw.c_str(), "active=%31s supported=%u", name, &r.supported) == 2)
        r.active = name;
    return r;
}

bool supported(unsigned mask, lq_isa isa) { return (mask & (1u << isa)) != 0; }

TEST(IsaEnv, ValuesSelectOrFallBackToScalar)
{
    const Report def = run_with(nullptr);
    ASSERT_FALSE(def.active.empty()) << def.raw;
    const unsigned mask = def.supported;
    EXPECT_EQ(mask, lq_isa_supported());
    // Unset: the best supported ISA.
    const lq_isa order[] = {LQ_ISA_AVX512, LQ_ISA_AVX2, LQ_ISA_NEON, LQ_ISA_SSE2, LQ_ISA_SCALAR};
    for (lq_isa isa : order) {
        if (supported(mask, isa)) {
            EXPECT_EQ(def.active, lq_isa_name(isa));
            break;
        }
    }
    // Exactly what the user wrote: the ISA when supported, else scalar. The
    // helper prints only its own report line (nothing from the library).
    for (const char *v : {"scalar", "sse2", "avx2", "avx512", "neon"}) {
        lq_isa isa;
        ASSERT_EQ(lq_isa_parse(v, &isa), LQ_OK);
        const Report r = run_with(v);
        EXPECT_EQ(r.active, supported(mask, isa) ? v : "scalar") << "LIBQUAT_ISA=" << v << ": " << r.raw;
        EXPECT_EQ(r.raw.find('\n'), r.raw.size() - 1) << r.raw;
    }
    for (const char *v : {"bogus", "AVX2", "sse2,avx2", " sse2"}) {
        const Report r = run_with(v);
        EXPECT_EQ(r.active, "scalar") << "LIBQUAT_ISA=" << v << ": " << r.raw;
        EXPECT_EQ(r.raw.find('\n'), r.raw.size() - 1) << r.raw;
    }
    // Empty counts as unset.
    EXPECT_EQ(run_with("").active, def.active);
#if defined(__x86_64__) && !defined(LQ_TEST_SCALAR_ONLY)
    EXPECT_EQ(run_with("sse2").active, "sse2");
#endif
}

}  // namespace
