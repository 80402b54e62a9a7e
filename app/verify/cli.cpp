#include "verify/cli.h"

#include "common/builtin_meshes.h"
#include "verify/checks.h"
#include "verify/ray_grid.h"

#include <libquat/libquat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <embree3/rtcore_config.h>

namespace lqverify {

namespace {

int parse_int(const std::string& flag, const std::string& text, int lo, int hi)
{
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE)
        throw UsageError(flag + " expects a whole number, not '" + text + "'");
    if (v < lo || v > hi)
        throw UsageError(flag + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " +
                         text);
    return int(v);
}

double parse_tolerance(const std::string& text)
{
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < 0)
        throw UsageError("--tolerance expects a finite number >= 0, not '" + text + "'");
    return v;
}

}  // namespace

std::string usage_text()
{
    std::string meshes;
    for (const std::string& m : lqapp::builtin_mesh_names())
        meshes += (meshes.empty() ? "" : ", ") + m;
    std::string checks;
    for (const CheckInfo& c : check_list())
        checks += (checks.empty() ? "" : ", ") + c.name;
    return "usage:\n"
           "  quat-verify [--mesh NAME|PATH] --a ROT --b ROT [options]  compare the mesh rotated by a and by b\n"
           "  quat-verify --paper [options]                             run every named check\n"
           "  quat-verify --check NAME [--check NAME ...] [options]     run the named checks\n"
           "  quat-verify --list-checks                                 list the checks\n"
           "\n"
           "options:\n"
           "  --mesh NAME|PATH   built-in mesh (" + meshes + ") or a mesh file (OBJ, OFF, PLY, STL);\n"
           "                     default book\n"
           "  --mesh-b NAME|PATH a different mesh for side b (compare mode only)\n"
           "  --a ROT, --b ROT   rotations: quat:w,x,y,z  axis:x,y,z,angle  rotvec:x,y,z\n"
           "                     euler:CONV:a,b,c (xyz extrinsic, XYZ intrinsic, ...)  matrix:m00,...,m22\n"
           "                     identity; angles in radians or with a deg suffix\n"
           "  --resolution N     rays per side per view (1.." + std::to_string(kMaxResolution) + ", default 256)\n"
           "  --views K          view directions (1.." + std::to_string(kMaxViews) + ", default 6: +-x, +-y, +-z;\n"
           "                     more from a spherical Fibonacci set)\n"
           "  --tolerance T      hit-distance tolerance relative to the mesh radius (default 1e-4)\n"
           "  --json             one JSON object on stdout, nothing else on stdout\n"
           "  --images DIR       write a.png, b.png, diff.png per comparison (DIR/<comparison>/ for checks)\n"
           "  --threads N        worker threads (default: all cores)\n"
           "  --quiet            no text report (the exit code tells; --json still prints)\n"
           "  --help, --version\n"
           "\n"
           "checks: " + checks + "\n"
           "exit status: 0 equal (every check passes), 1 different (a check fails), 2 usage or input error\n";
}

std::string version_text()
{
    return std::string("quat-verify ") + QUAT_VERIFY_VERSION + " (libquat " + lq_version_string() + ", Embree " +
           RTC_VERSION_STRING + ")\n";
}

CliOptions parse_cli(const std::vector<std::string>& args)
{
    CliOptions o;
    bool paper = false, list = false, help = false, version = false;
    bool seen_mesh = false, seen_mesh_b = false, seen_a = false, seen_b = false, seen_res = false, seen_views = false,
         seen_tol = false, seen_images = false, seen_threads = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string flag = args[i], value;
        bool has_inline = false;
        const std::size_t eq = flag.find('=');
        if (flag.rfind("--", 0) == 0 && eq != std::string::npos) {
            value = flag.substr(eq + 1);
            flag = flag.substr(0, eq);
            has_inline = true;
        }
        auto take = [&]() -> std::string {
            if (has_inline)
                return value;
            if (i + 1 >= args.size())
                throw UsageError(flag + " needs a value");
            return args[++i];
        };
        auto once = [&](bool& seen) {
            if (seen)
                throw UsageError(flag + " given twice");
            seen = true;
        };
        auto no_value = [&]() {
            if (has_inline)
                throw UsageError(flag + " takes no value");
        };
        if (flag == "--mesh") {
            once(seen_mesh);
            o.mesh = take();
            if (o.mesh.empty())
                throw UsageError("--mesh needs a built-in mesh name or a file path");
        } else if (flag == "--mesh-b") {
            once(seen_mesh_b);
            o.mesh_b = take();
            if (o.mesh_b.empty())
                throw UsageError("--mesh-b needs a built-in mesh name or a file path");
        } else if (flag == "--a") {
            once(seen_a);
            o.a = take();
        } else if (flag == "--b") {
            once(seen_b);
            o.b = take();
        } else if (flag == "--check") {
            o.checks.push_back(take());
        } else if (flag == "--resolution") {
            once(seen_res);
            o.resolution = parse_int(flag, take(), 1, kMaxResolution);
        } else if (flag == "--views") {
            once(seen_views);
            o.views = parse_int(flag, take(), 1, kMaxViews);
        } else if (flag == "--tolerance") {
            once(seen_tol);
            o.tolerance = parse_tolerance(take());
        } else if (flag == "--images") {
            once(seen_images);
            o.images = take();
            if (o.images.empty())
                throw UsageError("--images needs a directory");
        } else if (flag == "--threads") {
            once(seen_threads);
            o.threads = parse_int(flag, take(), 1, 1024);
        } else if (flag == "--paper") {
            no_value();
            paper = true;
        } else if (flag == "--list-checks") {
            no_value();
            list = true;
        } else if (flag == "--json") {
            no_value();
            o.json = true;
        } else if (flag == "--quiet") {
            no_value();
            o.quiet = true;
        } else if (flag == "--help" || flag == "-h") {
            help = true;
        } else if (flag == "--version") {
            version = true;
        } else if (flag.rfind("-", 0) == 0) {
            throw UsageError("unknown option " + flag + " (see --help)");
        } else {
            throw UsageError("unexpected argument '" + flag + "' (see --help)");
        }
    }
    if (help) {
        o.mode = Mode::Help;
        return o;
    }
    if (version) {
        o.mode = Mode::Version;
        return o;
    }
    const bool compare = seen_a || seen_b;
    const int modes = int(compare) + int(paper) + int(!o.checks.empty()) + int(list);
    if (modes == 0)
        throw UsageError("nothing to do: give --a and --b, --paper, --check NAME or --list-checks (see --help)");
    if (modes > 1)
        throw UsageError("choose one of --a/--b, --paper, --check and --list-checks");
    if (compare && !(seen_a && seen_b))
        throw UsageError(seen_a ? "--a needs --b to compare with" : "--b needs --a to compare with");
    if (seen_mesh_b && !compare)
        throw UsageError("--mesh-b is for comparing with --a and --b");
    if (std::size_t(o.views) * std::size_t(o.resolution) * std::size_t(o.resolution) > kMaxRays)
        throw UsageError("--views x --resolution^2 = " +
                         std::to_string(std::size_t(o.views) * std::size_t(o.resolution) * std::size_t(o.resolution)) +
                         " rays is more than the limit of " + std::to_string(kMaxRays));
    o.mode = compare ? Mode::Compare : paper ? Mode::Paper : list ? Mode::ListChecks : Mode::Checks;
    return o;
}

}  // namespace lqverify
