#include "fuzz/harness.h"

#include <cstdio>
#include <cstdlib>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace kinoplan {
namespace fuzz {

void AbortIfBroken(const Verdict& v) {
  if (v.broken.empty()) return;
  std::fprintf(stderr, "fuzz: contract broken: %s\n", v.broken.c_str());
  std::fflush(stderr);
  std::abort();
}

void CheckRefusalNames(absl::string_view message, absl::string_view name, Verdict* v) {
  const std::string prefix = absl::StrCat(name, ": ");
  if (message.empty()) {
    v->Break("refused with an empty message");
  } else if (!absl::StartsWith(message, prefix) || message.size() <= prefix.size()) {
    v->Break(absl::StrCat("refusal message does not start with \"", prefix,
                          "\" and a reason: \"", message, "\""));
  }
}

}  // namespace fuzz
}  // namespace kinoplan
