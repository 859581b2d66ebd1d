// Whole-file reads and atomic writes.
//
// Usage:
//   absl::Status s = kinoplan::WriteFileAtomically("out/result.json", text);
//   s = kinoplan::WriteFilesAtomically({{"out/result.json", json}, {"out/plan.svg", svg}});
//   absl::StatusOr<std::string> text = kinoplan::ReadFile("scenario.json");
//
// WriteFileAtomically writes `path.tmp.<pid>` beside `path`, flushes it and
// renames it over `path`, so a reader never sees a half-written file and a
// failed write leaves nothing behind. A process killed at any moment (even
// SIGKILL) leaves each file whole, old or new, never a prefix; the
// temporary of a killed write stays beside it (`*.tmp.<pid>`: readers of
// fixed names never take it; tools/kill_safety_test.sh).
//
// WriteFilesAtomically does the same for a set of files that belong together
// (a result and its picture, a model pair): every temporary is written and
// flushed first, and only when all are, they are renamed in order, so a
// failure leaves every old file untouched, and a kill mixes old and new
// files only in the microseconds between the renames (not while any is
// written).
#ifndef KINOPLAN_BASE_ATOMIC_FILE_H_
#define KINOPLAN_BASE_ATOMIC_FILE_H_

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace kinoplan {

absl::Status WriteFileAtomically(const std::string& path, absl::string_view contents);

// (path, contents) pairs; the error names the path that failed.
absl::Status WriteFilesAtomically(
    const std::vector<std::pair<std::string, std::string>>& files);

// Reads the whole file. Every refusal names the path and the reason, each
// case its own: NotFound "cannot open: No such file or directory",
// PermissionDenied "cannot open: Permission denied", InvalidArgument "is a
// directory, not a file", InvalidArgument "<N> bytes, more than the
// <max_bytes>-byte limit[ of <what>]" (checked before reading a regular
// file, and while reading anything else), Unavailable for another open or
// read error.
absl::StatusOr<std::string> ReadFile(
    const std::string& path, int64_t max_bytes = std::numeric_limits<int64_t>::max(),
    absl::string_view what = "");

}  // namespace kinoplan

#endif  // KINOPLAN_BASE_ATOMIC_FILE_H_
