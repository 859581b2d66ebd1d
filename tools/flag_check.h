// Exit code 2 for bad flags (absl::ParseCommandLine exits 1).
//
//   int main(int argc, char** argv) {
//     kinoplan::CheckFlagsOrExit2(argc, argv);   // before ParseCommandLine
//     absl::ParseCommandLine(argc, argv);
//
// Exits 2 with a message when argv has a flag that is not defined, a
// non-boolean flag without a value, or a value that does not parse.
#ifndef KINOPLAN_TOOLS_FLAG_CHECK_H_
#define KINOPLAN_TOOLS_FLAG_CHECK_H_

namespace kinoplan {

void CheckFlagsOrExit2(int argc, char** argv);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_FLAG_CHECK_H_
