#include "tools/cli.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/internal/program_name.h"
#include "absl/flags/internal/usage.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/flags/usage.h"
#include "absl/flags/usage_config.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace kinoplan {
namespace {

std::string Program() { return absl::flags_internal::ShortProgramInvocationName(); }

[[noreturn]] void ExitBadInput(absl::string_view message) {
  BadInput(message);
  std::exit(kExitBadInput);
}

// absl's usage flags (absl/flags/internal/usage.cc), handled before parsing.
bool IsUsageFlag(absl::string_view name) {
  return name == "help" || name == "helpfull" || name == "helpshort" || name == "helppackage" ||
         name == "helpon" || name == "helpmatch" || name == "version" ||
         name == "only_check_args";
}

// Every flag of the tools is defined in a file under tools/ (tools/BUILD:
// the only package that reads flags), so "this tool's flags" are those.
bool IsToolFlagFile(absl::string_view filename) { return absl::StrContains(filename, "tools/"); }

struct Arg {
  std::string text, name, value;
  bool has_value = false;
  bool is_flag = false;
};

Arg SplitArg(const std::string& text) {
  Arg a;
  a.text = text;
  if (text.size() < 2 || text[0] != '-') return a;  // positional (or "-")
  a.is_flag = true;
  const std::string body = text.substr(text[1] == '-' ? 2 : 1);
  const size_t eq = body.find('=');
  a.has_value = eq != std::string::npos;
  a.name = a.has_value ? body.substr(0, eq) : body;
  if (a.has_value) a.value = body.substr(eq + 1);
  return a;
}

// The flag checks of HandleHelpAndCheckFlags over `args` (argv without
// argv[0], or the lines of a --flagfile, which are checked the same way).
void CheckArgs(const std::vector<std::string>& args, const ToolSpec& spec, int depth) {
  int positional = 0;
  const int n = static_cast<int>(args.size());
  for (int i = 0; i < n; ++i) {
    const Arg a = SplitArg(args[i]);
    if (a.text == "--") {
      positional += n - i - 1;
      if (spec.max_positional >= 0 && positional > spec.max_positional) {
        ExitBadInput(absl::StrCat("unexpected argument '", args[i + 1],
                                  "' (see --help for the arguments this tool takes)"));
      }
      break;
    }
    if (!a.is_flag) {
      ++positional;
      if (spec.max_positional >= 0 && positional > spec.max_positional) {
        ExitBadInput(absl::StrCat("unexpected argument '", a.text, "' (this tool takes ",
                                  spec.max_positional == 0 ? "no" : "fewer",
                                  " positional arguments; see --help)"));
      }
      continue;
    }
    if (IsUsageFlag(a.name)) continue;
    if (a.name == "flagfile") {
      // absl reads these files itself and exits 1 on any error in them:
      // check them here, line by line, with the same rules.
      const std::string files = a.has_value ? a.value : (i + 1 < n ? args[++i] : "");
      if (files.empty()) ExitBadInput("missing value for flag --flagfile");
      if (depth > 8) ExitBadInput("--flagfile: nested more than 8 deep");
      for (absl::string_view file : absl::StrSplit(files, ',', absl::SkipEmpty())) {
        std::ifstream in{std::string(file)};
        if (!in) ExitBadInput(absl::StrCat("--flagfile: cannot open ", file));
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) {
          const absl::string_view t = absl::StripAsciiWhitespace(line);
          if (t.empty() || t[0] == '#') continue;  // absl skips these too
          if (t[0] != '-') {
            ExitBadInput(absl::StrCat("--flagfile: ", file, ": '", t, "' is not a flag"));
          }
          lines.emplace_back(t);
        }
        CheckArgs(lines, spec, depth + 1);
      }
      continue;
    }
    absl::CommandLineFlag* flag = absl::FindCommandLineFlag(a.name);
    if (flag == nullptr && !a.has_value && a.name.rfind("no", 0) == 0) {
      absl::CommandLineFlag* negated = absl::FindCommandLineFlag(a.name.substr(2));
      if (negated != nullptr && negated->IsOfType<bool>()) continue;
    }
    if (flag == nullptr) {
      for (const auto& [old_name, new_name] : spec.renamed) {
        if (a.name == old_name) {
          ExitBadInput(absl::StrCat("--", old_name, " was renamed: use --", new_name,
                                    " (the same value)"));
        }
      }
      ExitBadInput(absl::StrCat("unknown flag --", a.name, " (see --help)"));
    }
    std::string value = a.value;
    if (!a.has_value) {
      if (flag->IsOfType<bool>()) continue;
      if (i + 1 >= n) ExitBadInput(absl::StrCat("missing value for flag --", a.name));
      value = args[++i];
    }
    std::string error;
    if (!flag->ParseFrom(value, &error)) {
      ExitBadInput(absl::StrCat("bad value for --", a.name, ": ", error));
    }
  }
}

}  // namespace

std::string VersionString() {
  std::string mode;
#if defined(__OPTIMIZE__)
  mode = "optimized build";
#else
  mode = "unoptimized build";
#endif
#if defined(NDEBUG)
  mode += ", NDEBUG defined (assert() off; KINOPLAN_CHECK invariants stay on)";
#else
  mode += ", NDEBUG not defined (assert() on; KINOPLAN_CHECK invariants on)";
#endif
  return absl::StrCat("kinoplan ", kKinoplanVersion, "\n", mode, "\n");
}

int BadInput(absl::string_view message) {
  std::cerr << Program() << ": error: " << message << "\n";
  return kExitBadInput;
}

int Bug(absl::string_view message) {
  std::cerr << Program() << ": BUG: " << message << "\n";
  return kExitBug;
}

int NoSolution(absl::string_view message) {
  std::cerr << Program() << ": no solution: " << message << "\n";
  return kExitNoSolution;
}

void HandleHelpAndCheckFlags(int argc, char** argv, const ToolSpec& spec) {
  if (argc > 0) absl::flags_internal::SetProgramInvocationName(argv[0]);
  absl::FlagsUsageConfig config;
  config.contains_help_flags = IsToolFlagFile;
  config.contains_helpshort_flags = IsToolFlagFile;
  config.contains_helppackage_flags = IsToolFlagFile;
  config.version_string = VersionString;
  absl::SetFlagsUsageConfig(config);
  if (!spec.usage.empty()) absl::SetProgramUsageMessage(spec.usage);

  // Help and version first: they exit 0 whatever else the line holds.
  bool usage_asked = false;
  for (int i = 1; i < argc; ++i) {
    const Arg a = SplitArg(argv[i]);
    if (a.text == "--") break;
    if (a.is_flag && IsUsageFlag(a.name) && a.name != "only_check_args") {
      usage_asked |= absl::flags_internal::DeduceUsageFlags(a.name, a.value);
    }
  }
  if (usage_asked) {
    absl::flags_internal::HandleUsageFlags(std::cout, absl::ProgramUsageMessage());
    std::cout.flush();
    std::exit(kExitOk);
  }

  std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  CheckArgs(args, spec, /*depth=*/0);
}

std::vector<std::string> InitTool(int argc, char** argv, const ToolSpec& spec) {
  HandleHelpAndCheckFlags(argc, argv, spec);
  const std::vector<char*> parsed = absl::ParseCommandLine(argc, argv);
  std::vector<std::string> positional(parsed.begin() + (parsed.empty() ? 0 : 1), parsed.end());
  for (const std::string& name : spec.required) {
    absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
    if (flag == nullptr || !flag->IsOfType<std::string>()) {
      std::cerr << Program() << ": BUG: required flag --" << name
                << " is not a string flag of this tool\n";
      std::exit(kExitBug);
    }
    if (flag->CurrentValue().empty()) {
      ExitBadInput(absl::StrCat("--", name, " is required (see --help)"));
    }
  }
  return positional;
}

}  // namespace kinoplan
