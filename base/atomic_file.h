// Whole-file reads and atomic writes.
//
// Usage:
//   absl::Status s = kinoplan::WriteFileAtomically("out/result.json", text);
//   absl::StatusOr<std::string> text = kinoplan::ReadFile("scenario.json");
//
// WriteFileAtomically writes `path.tmp.<pid>` beside `path`, flushes it and
// renames it over `path`, so a reader never sees a half-written file and a
// failed write leaves nothing behind.
#ifndef KINOPLAN_BASE_ATOMIC_FILE_H_
#define KINOPLAN_BASE_ATOMIC_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace kinoplan {

absl::Status WriteFileAtomically(const std::string& path, absl::string_view contents);

// Reads the whole file; NotFound / Unavailable name the path and the reason.
absl::StatusOr<std::string> ReadFile(const std::string& path);

}  // namespace kinoplan

#endif  // KINOPLAN_BASE_ATOMIC_FILE_H_
