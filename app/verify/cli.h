// The quat-verify command line: parsing (no side effects) and running.
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lqverify {

// A command line that cannot be run; the message names the problem.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Mode { Compare, Paper, Checks, ListChecks, Help, Version };

struct CliOptions {
    Mode mode = Mode::Compare;
    std::string mesh = "book";  // built-in name or file path
    std::string mesh_b;         // "" = the same mesh on side b
    std::string a, b;           // rotation texts (lqapp::parse_rotation)
    std::vector<std::string> checks;
    int resolution = 256;
    int views = 6;
    double tolerance = 1e-4;
    bool json = false;
    bool quiet = false;
    std::string images;  // "" = none
    int threads = 0;     // 0 = all cores
};

// Parses the arguments after the program name ("--opt value" or
// "--opt=value"). Throws UsageError for an unknown flag, a missing or
// malformed value, a repeated single-valued option, or a combination that
// names no mode or two modes. Rotation texts, mesh names and check names
// are checked by run_cli.
CliOptions parse_cli(const std::vector<std::string>& args);

// The text --help prints (the SYNOPSIS and OPTIONS of quat-verify.1).
std::string usage_text();
std::string version_text();

// Exit codes.
constexpr int kExitEqual = 0;
constexpr int kExitDifferent = 1;
constexpr int kExitUsage = 2;

// Runs the parsed command line: output (text or JSON) on `out`, messages
// on `err`. Returns kExitEqual, kExitDifferent or kExitUsage; catches
// every exception (bad rotation, unreadable mesh, image or Embree failure)
// and turns it into a message on `err` and kExitUsage.
int run_cli(const CliOptions& options, std::ostream& out, std::ostream& err);

// parse_cli + run_cli, with a usage error reported on `err` (exit 2).
int main_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace lqverify
