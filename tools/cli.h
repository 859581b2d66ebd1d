// The one command-line convention of every //tools binary (README "Tools").
//
//   int main(int argc, char** argv) {
//     const std::vector<std::string> args = kinoplan::InitTool(argc, argv, {
//         .usage = "steer --system=... --mode=full|pff --from=... --to=...",
//         .required = {"system", "mode", "from", "to"},
//         .renamed = {{"model", "model_dir"}}});
//     ... absl::GetFlag(FLAGS_...) ...
//     if (bad) return kinoplan::BadInput("--count: must be >= 1, got 0");
//
// InitTool, before any tool code runs:
//  - --help, --helpshort (this tool's flags: every flag defined under tools/,
//    so the thin fixed-planner binaries list the flags of plan_main.cc),
//    --helpfull (every flag, absl's included), --helpon/--helpmatch/
//    --helppackage and --version ("kinoplan <version>" and the build mode
//    read from the compiler: optimised or not, assertions on or off) print on
//    stdout and exit 0;
//  - an unknown flag (with a hint for a renamed one), a non-boolean flag
//    without a value, a value that does not parse (number, bool, ...), a
//    positional argument the tool does not take, an unreadable --flagfile or
//    any of these in one, or a required flag left empty exits 2 with
//    "<tool>: error: <message naming the flag>" on stderr (absl's own
//    ParseCommandLine would exit 1 for the flag errors).
// Then it parses the flags and returns the positional arguments (argv[0]
// excluded).
//
// Exit codes (kExit*): 0 done, 1 internal bug (a failed independent check,
// a broken invariant), 2 bad input naming the flag or file, 3 no solution.
// Streams: stdout carries what was asked for, in a machine-readable form
// (JSON lines, CSV) or the --help/--version text; everything for people
// (progress, summaries, warnings, errors) goes to stderr.
#ifndef KINOPLAN_TOOLS_CLI_H_
#define KINOPLAN_TOOLS_CLI_H_

#include <string>
#include <utility>
#include <vector>

#include "absl/strings/string_view.h"

namespace kinoplan {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBug = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoSolution = 3;

// The project's version, printed by every tool's --version.
inline constexpr char kKinoplanVersion[] = "0.1.0";

struct ToolSpec {
  std::string usage;  // one synopsis line, shown first by --help
  // String flags that must be given and non-empty.
  std::vector<std::string> required;
  // Old spelling -> new name: `--old` is refused with exit 2 and a hint.
  std::vector<std::pair<std::string, std::string>> renamed;
  // How many positional arguments the tool takes (-1: any number).
  int max_positional = 0;
};

// See the top of this file. Exits (0 or 2) instead of returning when the
// command line asks for help/version or is bad.
std::vector<std::string> InitTool(int argc, char** argv, const ToolSpec& spec);

// The part of InitTool before parsing: the usage config, help/version and
// the flag-syntax checks. For a main that still calls
// absl::ParseCommandLine itself (tools/compare.cc until it moves to
// InitTool); new code calls InitTool.
void HandleHelpAndCheckFlags(int argc, char** argv, const ToolSpec& spec);

// "kinoplan 0.1.0" and the build mode, one line each (what --version prints).
std::string VersionString();

// Prints "<tool>: error: <message>" on stderr and returns kExitBadInput.
int BadInput(absl::string_view message);
// Prints "<tool>: BUG: <message>" on stderr and returns kExitBug.
int Bug(absl::string_view message);
// Prints "<tool>: no solution: <message>" on stderr and returns kExitNoSolution.
int NoSolution(absl::string_view message);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_CLI_H_
