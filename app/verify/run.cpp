// run_cli: the modes of quat-verify on top of Verifier and the checks.
#include "verify/checks.h"
#include "verify/cli.h"
#include "verify/report.h"
#include "verify/rotate.h"

#include "common/builtin_meshes.h"
#include "common/mesh_io.h"
#include "common/rotation_input.h"

#include <libquat/libquat.h>

#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <set>

namespace lqverify {

namespace {

// Bad input named by the user: reported with exit code 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

lqapp::Mesh load_named_mesh(const std::string& flag, const std::string& name)
{
    if (lqapp::is_builtin_mesh(name))
        return lqapp::builtin_mesh(name);
    try {
        return lqapp::load_mesh(name);
    } catch (const lqapp::MeshError& e) {
        // A bare word was probably meant as a built-in.
        std::string known;
        if (name.find_first_of("/.") == std::string::npos) {
            for (const std::string& m : lqapp::builtin_mesh_names())
                known += (known.empty() ? " (built-in meshes: " : ", ") + m;
            known += ")";
        }
        throw InputError(flag + " " + name + ": " + e.what() + known);
    }
}

lq_quatd parse_rotation_flag(const std::string& flag, const std::string& text)
{
    try {
        return lqapp::parse_rotation(text);
    } catch (const std::invalid_argument& e) {
        throw InputError(flag + " '" + text + "': " + e.what());
    }
}

std::vector<const CheckInfo*> selected_checks(const CliOptions& o)
{
    std::vector<const CheckInfo*> out;
    if (o.mode == Mode::Paper) {
        for (const CheckInfo& c : check_list())
            out.push_back(&c);
        return out;
    }
    std::set<std::string> seen;
    for (const std::string& name : o.checks) {
        const CheckInfo* c = find_check(name);
        if (!c) {
            std::string known;
            for (const CheckInfo& k : check_list())
                known += (known.empty() ? "" : ", ") + k.name;
            throw InputError("--check " + name + ": no such check (known: " + known + ")");
        }
        if (seen.insert(name).second)
            out.push_back(c);
    }
    return out;
}

void list_checks(const CliOptions& o, std::ostream& out)
{
    if (o.json) {
        out << "{\"checks\":[";
        bool first = true;
        for (const CheckInfo& c : check_list()) {
            out << (first ? "" : ",") << "{\"name\":" << json_string(c.name)
                << ",\"summary\":" << json_string(c.summary) << "}";
            first = false;
        }
        out << "]}\n";
        return;
    }
    for (const CheckInfo& c : check_list())
        out << c.name << std::string(c.name.size() < 16 ? 16 - c.name.size() : 1, ' ') << c.summary << "\n";
}

int run_checked(const CliOptions& o, std::ostream& out)
{
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<tbb::global_control> threads;
    if (o.threads > 0)
        threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                        std::size_t(o.threads));

    // Everything the user named is checked before any ray is cast.
    lq_quatd qa{1, 0, 0, 0}, qb{1, 0, 0, 0};
    std::vector<const CheckInfo*> checks;
    if (o.mode == Mode::Compare) {
        qa = parse_rotation_flag("--a", o.a);
        qb = parse_rotation_flag("--b", o.b);
    } else {
        checks = selected_checks(o);
    }
    const lqapp::Mesh mesh = load_named_mesh("--mesh", o.mesh);
    lqapp::Mesh mesh_b;
    if (!o.mesh_b.empty()) {
        mesh_b = load_named_mesh("--mesh-b", o.mesh_b);
        const std::string problem = lqapp::validate(mesh_b);
        if (!problem.empty())
            throw InputError("--mesh-b " + o.mesh_b + ": " + problem);
    }

    VerifyOptions vo;
    vo.resolution = o.resolution;
    vo.views = o.views;
    vo.tolerance = o.tolerance;
    vo.images_dir = o.images;
    vo.threads = o.threads;
    std::unique_ptr<Verifier> verifier;
    try {
        verifier = std::make_unique<Verifier>(mesh, vo);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--mesh ") + o.mesh + ": " + e.what());
    }
    Verifier& v = *verifier;

    RunReport report;
    if (o.mode == Mode::Compare) {
        report.mode = "compare";
        if (!o.mesh_b.empty())
            v.include_in_bounds(mesh_b.positions);
        const lqapp::Mesh& side_b = o.mesh_b.empty() ? mesh : mesh_b;
        Pose a{o.a, rotate_positions(mesh.positions, v.center(), qa, RotationPath::BatchDouble), nullptr};
        Pose b{o.b, rotate_positions(side_b.positions, v.center(), qb, RotationPath::BatchDouble), &side_b.triangles};
        if (!o.mesh_b.empty())
            b.label += " on " + side_b.name;
        CheckResult result{"compare", {}, {}, {}};
        result.comparisons.push_back(v.compare("compare", a, b, Verdict::Equal, ""));
        const double angle = lq_quatd_angular_distance(qa, qb);
        char note[96];
        std::snprintf(note, sizeof note, "angle between a and b: %.6g rad (%.6g deg)", angle,
                      angle * 57.295779513082320877);
        result.notes.push_back("a = " + lqapp::format_rotation(qa));
        result.notes.push_back("b = " + lqapp::format_rotation(qb));
        result.notes.push_back(note);
        report.checks.push_back(std::move(result));
    } else {
        report.mode = "checks";
        for (const CheckInfo* c : checks)
            report.checks.push_back(c->run(v));
    }

    report.mesh_name = mesh.name;
    report.triangles = mesh.triangle_count();
    report.radius = v.radius();
    report.resolution = o.resolution;
    report.views = o.views;
    report.tolerance = o.tolerance;
    report.rays = v.rays_cast();
    report.trace_seconds = v.trace_seconds();
    report.isa = lq_isa_name(lq_isa_active());
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.json)
        write_json(out, report);
    else if (!o.quiet)
        write_text(out, report);
    return report.passed() ? kExitEqual : kExitDifferent;
}

}  // namespace

int run_cli(const CliOptions& o, std::ostream& out, std::ostream& err)
{
    try {
        switch (o.mode) {
        case Mode::Help: out << usage_text(); return kExitEqual;
        case Mode::Version: out << version_text(); return kExitEqual;
        case Mode::ListChecks: list_checks(o, out); return kExitEqual;
        default: return run_checked(o, out);
        }
    } catch (const InputError& e) {
        err << "quat-verify: " << e.what() << "\n";
    } catch (const EmbreeError& e) {
        err << "quat-verify: " << e.what() << "\n";
    } catch (const ImageError& e) {
        err << "quat-verify: --images: " << e.what() << "\n";
    } catch (const std::bad_alloc&) {
        err << "quat-verify: out of memory (try a smaller --resolution or fewer --views)\n";
    } catch (const std::exception& e) {
        err << "quat-verify: " << e.what() << "\n";
    }
    return kExitUsage;
}

int main_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    CliOptions options;
    try {
        options = parse_cli(args);
    } catch (const UsageError& e) {
        err << "quat-verify: " << e.what() << "\n";
        return kExitUsage;
    }
    return run_cli(options, out, err);
}

}  // namespace lqverify
