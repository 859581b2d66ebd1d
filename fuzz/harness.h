// The contract every fuzz harness checks, shared by the libFuzzer binaries
// (clang, `tools/dev.sh fuzz`) and the corpus replay tests (gcc, `bazel test`).
//
//   // collision/fuzz/scenario_fuzzer.cc
//   kinoplan::fuzz::Verdict kinoplan::fuzz::CheckInput(const uint8_t* data, size_t size) {
//     Verdict v;
//     absl::StatusOr<Scenario> s = ParseScenario(AsText(data, size), "fuzz.json");
//     v.accepted = s.ok();
//     if (!s.ok() && s.status().message().empty()) v.broken = "refused with an empty message";
//     return v;
//   }
//   KINOPLAN_FUZZ_TARGET()   // LLVMFuzzerTestOneInput: CheckInput, abort if broken
//
// A parser of outside input must, for ANY bytes, return: either OK (and then
// the harness checks what it can of the result, e.g. that it writes back to
// the same bytes) or a non-OK status whose message names the input and the
// reason; never crash, hang, read out of bounds, hit undefined behaviour or
// allocate without bound. Sanitizers catch the low-level failures; `broken`
// carries the high-level ones (an empty message, a round trip that differs).
// libFuzzer sees a broken contract as a crash (abort) and saves the input.
//
// Each harness binary / replay test links exactly one CheckInput.
#ifndef KINOPLAN_FUZZ_HARNESS_H_
#define KINOPLAN_FUZZ_HARNESS_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/strings/string_view.h"

namespace kinoplan {
namespace fuzz {

// What one input did.
struct Verdict {
  bool accepted = false;  // the parser returned OK (on the input as given)
  std::string broken;     // non-empty: the contract the parser broke on this input
  void Break(absl::string_view what) {
    if (broken.empty()) broken = std::string(what);
  }
};

// Defined by each harness.
Verdict CheckInput(const uint8_t* data, size_t size);

// Prints `v.broken` to stderr and aborts when it is non-empty.
void AbortIfBroken(const Verdict& v);

inline absl::string_view AsText(const uint8_t* data, size_t size) {
  return absl::string_view(reinterpret_cast<const char*>(data), size);
}

// The contract on a refusal: a message that starts with `name + ": "` and
// says something after it. Records the breach in `v`.
void CheckRefusalNames(absl::string_view message, absl::string_view name, Verdict* v);

}  // namespace fuzz
}  // namespace kinoplan

// The libFuzzer entry point of a harness: CheckInput, abort on a breach.
#define KINOPLAN_FUZZ_TARGET()                                                    \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {      \
    ::kinoplan::fuzz::AbortIfBroken(::kinoplan::fuzz::CheckInput(data, size));   \
    return 0;                                                                     \
  }

#endif  // KINOPLAN_FUZZ_HARNESS_H_
