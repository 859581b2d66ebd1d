// Fuzz harness of the one flag / metadata value parser that lives in a
// library rather than in tools/: learning/car_model.h ParseCarFeatureSet
// (train's --features, the "features" of a model file's metadata). See
// fuzz/harness.h for the contract.
//
// Checked on every input: accepted exactly when the text is a feature set's
// name (CarFeatureSetName gives it back); a refusal names the value and the
// choices.
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "fuzz/harness.h"
#include "learning/car_model.h"

namespace kinoplan {
namespace fuzz {

Verdict CheckInput(const uint8_t* data, size_t size) {
  Verdict v;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const absl::StatusOr<CarFeatureSet> set = ParseCarFeatureSet(text);
  v.accepted = set.ok();
  if (set.ok()) {
    if (CarFeatureSetName(*set) != text) v.Break("accepted a value that is not a set's name");
    if (CarFeatureDim(*set) > kMaxCarFeatures) v.Break("more features than kMaxCarFeatures");
    return v;
  }
  if (text == "body" || text == "world") v.Break(absl::StrCat("refused \"", text, "\""));
  const std::string message(set.status().message());
  if (!absl::StrContains(message, absl::StrCat("\"", text, "\"")) ||
      !absl::StrContains(message, "body or world")) {
    v.Break(absl::StrCat("refusal does not name the value and the choices: ", message));
  }
  return v;
}

}  // namespace fuzz
}  // namespace kinoplan

KINOPLAN_FUZZ_TARGET()
