// Deprecated: tools/cli.h's InitTool is the convention. Kept for
// tools/compare.cc until it calls InitTool; same checks (and --help /
// --version exit 0), via the one implementation in tools/cli.cc.
//
//   kinoplan::CheckFlagsOrExit2(argc, argv);   // before ParseCommandLine
//   absl::ParseCommandLine(argc, argv);
#ifndef KINOPLAN_TOOLS_FLAG_CHECK_H_
#define KINOPLAN_TOOLS_FLAG_CHECK_H_

#include "tools/cli.h"

namespace kinoplan {

inline void CheckFlagsOrExit2(int argc, char** argv) {
  ToolSpec spec;
  spec.max_positional = -1;
  HandleHelpAndCheckFlags(argc, argv, spec);
}

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_FLAG_CHECK_H_
