// The quat-verify command line, run as a process: exit codes (0 equal,
// 1 different, 2 usage or input error, never a crash), messages on stderr,
// --json on stdout only, --images writing three PNGs.
#include "common/builtin_meshes.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
    int code = -1;  // -1: killed by a signal (a crash)
    std::string out, err;
};

fs::path work_dir()
{
    static const fs::path dir = [] {
        fs::path d = fs::path(::testing::TempDir()) / ("quat_verify_cli_" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

std::string read_file(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Result run(const std::string& args)
{
    const fs::path err = work_dir() / "stderr.txt";
    const std::string cmd = std::string("'") + QUAT_VERIFY_EXE + "' " + args + " 2>'" + err.string() + "'";
    Result r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe)
        return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0)
        r.out.append(buf, n);
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = read_file(err);
    return r;
}

const std::string kSmall = " --resolution 64 --quiet";

// An OBJ of the book, written here (not through the code under test), with
// one vertex optionally moved.
fs::path write_book_obj(const std::string& name, int moved_vertex, float shift)
{
    const lqapp::Mesh book = lqapp::builtin_mesh("book");
    const fs::path p = work_dir() / name;
    std::ofstream out(p);
    char line[128];
    for (std::size_t i = 0; i < book.vertex_count(); ++i) {
        float v[3] = {book.positions[3 * i], book.positions[3 * i + 1], book.positions[3 * i + 2]};
        if (int(i) == moved_vertex)
            for (float& c : v)
                c += shift;
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v[0], v[1], v[2]);
        out << line;
    }
    for (std::size_t t = 0; t < book.triangle_count(); ++t)
        out << "f " << book.triangles[3 * t] + 1 << " " << book.triangles[3 * t + 1] + 1 << " "
            << book.triangles[3 * t + 2] + 1 << "\n";
    return p;
}

// ---- verdicts ---------------------------------------------------------------

TEST(Cli, EqualRotationsExitZero)
{
    EXPECT_EQ(run("--a euler:xyz:0,0,180deg --b axis:0,0,1,180deg" + kSmall).code, 0);
    EXPECT_EQ(run("--a euler:xyz:180deg,180deg,0 --b euler:xyz:0,0,-180deg" + kSmall).code, 0);
    EXPECT_EQ(run("--a=identity --b=quat:2,0,0,0" + kSmall).code, 0);
    EXPECT_EQ(run("--mesh torus --a rotvec:0.1,0.2,0.3 --b rotvec:0.1,0.2,0.3" + kSmall).code, 0);
}

TEST(Cli, RotationOffByAHundredthOfADegreeExitsOne)
{
    const Result r = run("--a axis:1,2,3,40deg --b axis:1,2,3,40.01deg --resolution 64");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.out.find("verdict: different"), std::string::npos) << r.out;
}

TEST(Cli, SwappedEulerConventionExitsOne)
{
    EXPECT_EQ(run("--a euler:xyz:30deg,20deg,40deg --b euler:XYZ:30deg,20deg,40deg" + kSmall).code, 1);
}

TEST(Cli, PerturbedVertexExitsOne)
{
    const fs::path good = write_book_obj("book.obj", -1, 0);
    const fs::path moved = write_book_obj("book_moved.obj", 0, 0.02f);
    const std::string base = " --a identity --b identity" + kSmall;
    EXPECT_EQ(run("--mesh '" + good.string() + "' --mesh-b '" + good.string() + "'" + base).code, 0);
    const Result r = run("--mesh '" + good.string() + "' --mesh-b '" + moved.string() + "'" + base);
    EXPECT_EQ(r.code, 1) << r.err;
}

TEST(Cli, PaperPassesAndEveryCheckRunsAlone)
{
    const Result paper = run("--paper --resolution 64");
    EXPECT_EQ(paper.code, 0) << paper.out << paper.err;
    EXPECT_NE(paper.out.find("7 of 7 checks pass"), std::string::npos) << paper.out;
    EXPECT_EQ(run("--check six-triples --check sensitivity" + kSmall).code, 0);
}

// ---- usage and input errors -------------------------------------------------

void expect_usage_error(const std::string& args, const std::string& message_part)
{
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(message_part), std::string::npos) << args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
}

TEST(Cli, UsageErrorsExitTwoWithAMessage)
{
    expect_usage_error("--frobnicate", "unknown option --frobnicate");
    expect_usage_error("--a identity --b", "--b needs a value");
    expect_usage_error("--a identity", "--a needs --b");
    expect_usage_error("", "nothing to do");
    expect_usage_error("--paper --a identity --b identity", "choose one");
    expect_usage_error("--paper --resolution 0", "--resolution must be between");
    expect_usage_error("--paper --resolution lots", "--resolution expects a whole number");
    expect_usage_error("--paper --views -3", "--views must be between");
    expect_usage_error("--paper --tolerance nan", "--tolerance expects");
    expect_usage_error("--paper --json=yes", "--json takes no value");
    expect_usage_error("--paper --paper --resolution 64 --resolution 32", "given twice");
    expect_usage_error("--check no-such-check", "no such check");
    expect_usage_error("stray", "unexpected argument");
}

TEST(Cli, BadRotationTextExitsTwo)
{
    expect_usage_error("--a banana --b identity", "--a 'banana'");
    expect_usage_error("--a identity --b quat:0,0,0,0", "--b 'quat:0,0,0,0'");
    expect_usage_error("--a euler:xyq:1,2,3 --b identity", "--a");
    expect_usage_error("--a identity --b matrix:1,0,0,0,1,0,0,0,2", "--b");
    expect_usage_error("--a axis:0,0,0,1 --b identity", "--a");
    expect_usage_error("--a quat:nan,0,0,1 --b identity", "--a");
}

TEST(Cli, MissingOrMalformedMeshExitsTwo)
{
    const fs::path missing = work_dir() / "does_not_exist.obj";
    expect_usage_error("--mesh '" + missing.string() + "' --a identity --b identity", "does_not_exist.obj");
    const fs::path garbage = work_dir() / "garbage.obj";
    std::ofstream(garbage) << "this is not\x01 an obj file\nf 1 2 99\n";
    expect_usage_error("--mesh '" + garbage.string() + "' --a identity --b identity", "garbage.obj");
    const fs::path empty = work_dir() / "empty.off";
    std::ofstream(empty) << "";
    expect_usage_error("--mesh '" + empty.string() + "' --paper", "empty.off");
    expect_usage_error("--mesh no-such-builtin --a identity --b identity", "built-in meshes");
}

TEST(Cli, MeshOfZeroExtentExitsTwo)
{
    // A valid file whose triangle is one point: nothing to ray-cast.
    const fs::path point = work_dir() / "point.obj";
    std::ofstream(point) << "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n";
    expect_usage_error("--mesh '" + point.string() + "' --a identity --b identity", "zero extent");
}

TEST(Cli, TooManyRaysExitsTwo)
{
    expect_usage_error("--paper --resolution 8192 --views 6", "more than the limit");
}

TEST(Cli, SmallestGridAndExactToleranceWork)
{
    // One ray (through the centre of the book, which it hits) and a zero
    // tolerance: the same rotation twice is bit-identical geometry.
    const Result one = run("--a axis:1,1,0,30deg --b axis:1,1,0,30deg --resolution 1 --views 1 --tolerance 0 --json");
    EXPECT_EQ(one.code, 0) << one.err;
    EXPECT_NE(one.out.find("\"rays\":1,\"hits_a\":1"), std::string::npos) << one.out;
    EXPECT_EQ(run("--a identity --b identity --tolerance 0" + kSmall).code, 0);
}

TEST(Cli, UnwritableImageDirectoryExitsTwo)
{
    const fs::path file = work_dir() / "a_file";
    std::ofstream(file) << "x";
    expect_usage_error("--a identity --b identity --resolution 8 --images '" + (file / "sub").string() + "'",
                       "--images");
}

// ---- output -------------------------------------------------------------------

TEST(Cli, HelpVersionAndListChecks)
{
    const Result help = run("--help");
    EXPECT_EQ(help.code, 0);
    for (const char* part : {"--resolution", "--views", "--tolerance", "--json", "--images", "--threads", "--quiet",
                             "--list-checks", "--paper", "--check", "exit status"})
        EXPECT_NE(help.out.find(part), std::string::npos) << part;
    const Result version = run("--version");
    EXPECT_EQ(version.code, 0);
    EXPECT_EQ(version.out.rfind("quat-verify ", 0), 0u) << version.out;
    const Result list = run("--list-checks");
    EXPECT_EQ(list.code, 0);
    for (const char* name : {"six-triples", "quat-vs-matrix", "q-vs-minus-q", "paper-matrices", "slerp-vs-euler",
                             "simd-vs-scalar", "sensitivity"})
        EXPECT_NE(list.out.find(name), std::string::npos) << name;
}

TEST(Cli, JsonIsOneObjectAndParses)
{
    const Result r = run("--a identity --b axis:0,0,1,1deg --resolution 32 --json --threads 1");
    EXPECT_EQ(r.code, 1);
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.front(), '{');
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);  // one line, nothing else
    for (const char* key : {"\"verdict\":\"different\"", "\"comparisons\":[", "\"rays\":", "\"hits_a\":",
                            "\"hits_b\":", "\"mismatches\":{\"hit_miss\":", "\"max_distance_difference\":",
                            "\"tolerance\":0.0001", "\"rays_per_second\":", "\"seconds\":", "\"isa\":"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key;

    const std::string python = PYTHON3_EXE;
    if (python.empty())
        GTEST_SKIP() << "python3 not found: JSON not parsed by an independent reader";
    const fs::path json = work_dir() / "out.json";
    std::ofstream(json) << r.out;
    const std::string script =
        "import json,sys; d=json.load(open(sys.argv[1])); c=d['comparisons'][0]; "
        "assert d['verdict']=='different'; assert c['rays']==6*32*32; "
        "assert c['verdict']=='different'; assert sum(c['mismatches'].values())>0; "
        "assert isinstance(d['rays_per_second'],(int,float)); assert d['checks'][0]['passed'] is False";
    EXPECT_EQ(std::system(("'" + python + "' -c \"" + script + "\" '" + json.string() + "'").c_str()), 0);

    const Result paper = run("--paper --resolution 16 --json");
    std::ofstream(json) << paper.out;
    EXPECT_EQ(std::system(("'" + python + "' -c \"import json,sys; d=json.load(open(sys.argv[1])); "
                           "assert len(d['checks'])==7\" '" + json.string() + "'")
                              .c_str()),
              0)
        << paper.out;
}

std::uint32_t be32(const std::string& s, std::size_t at)
{
    return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

TEST(Cli, ImagesWritesThreeValidPngs)
{
    const fs::path dir = work_dir() / "images" / "nested";  // created with its parents
    fs::remove_all(work_dir() / "images");
    const Result r = run("--a identity --b axis:0,0,1,5deg --resolution 20 --views 7 --quiet --images '" +
                         dir.string() + "'");
    EXPECT_EQ(r.code, 1) << r.err;
    for (const char* name : {"a.png", "b.png", "diff.png"}) {
        const std::string png = read_file(dir / name);
        ASSERT_GT(png.size(), 33u) << name;
        EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
        EXPECT_EQ(png.substr(12, 4), "IHDR") << name;
        EXPECT_EQ(be32(png, 16), 7u * 20) << name;  // seven views side by side
        EXPECT_EQ(be32(png, 20), 20u) << name;
        EXPECT_EQ(std::uint8_t(png[24]), 8) << name;                                  // bit depth
        EXPECT_EQ(std::uint8_t(png[25]), std::string(name) == "diff.png" ? 2 : 0) << name;  // RGB / grey
    }
    // Checks write one sub-directory per comparison.
    const fs::path checks = work_dir() / "check_images";
    EXPECT_EQ(run("--check q-vs-minus-q --resolution 8 --quiet --images '" + checks.string() + "'").code, 0);
    EXPECT_TRUE(fs::exists(checks / "q-vs-minus-q-1" / "diff.png"));
}

}  // namespace
