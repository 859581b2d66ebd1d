// Fuzz harness of the tools' list and number flag values (tools/flag_values.h):
// the same bytes go through every parser as the value of a flag "--fuzz".
// See fuzz/harness.h for the contract.
//
// Checked on every input, for each parser: a refusal names the flag
// ("--fuzz: ..."); an accepted value satisfies what the header promises
// (finite numbers, the count asked for, integers within the range, names of
// the allowed characters and none twice, lo <= hi, 0 <= i < n) and writes
// back to a text that parses to the same values; the parsers agree with one
// another (an interval is a list of two numbers, an integer list is a
// number list, a range-limited integer list is the unlimited one filtered).
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "fuzz/harness.h"
#include "tools/flag_values.h"

namespace kinoplan {
namespace fuzz {
namespace {

constexpr char kFlag[] = "fuzz";
constexpr char kName[] = "--fuzz";

template <typename T>
bool Accepted(const absl::StatusOr<T>& r, Verdict* v) {
  if (!r.ok()) CheckRefusalNames(r.status().message(), kName, v);
  return r.ok();
}

std::string Numbers(const std::vector<double>& xs) {
  std::vector<std::string> parts;
  for (double x : xs) parts.push_back(absl::StrFormat("%.17g", x));
  return absl::StrJoin(parts, ",");
}

}  // namespace

Verdict CheckInput(const uint8_t* data, size_t size) {
  Verdict v;
  const absl::string_view text = AsText(data, size);

  const absl::StatusOr<std::vector<double>> numbers = ParseNumberList(kFlag, text);
  if (Accepted(numbers, &v)) {
    v.accepted = true;
    for (double x : *numbers) {
      if (!std::isfinite(x)) v.Break("ParseNumberList accepted a non-finite number");
    }
    const size_t n = numbers->size();
    const size_t counts[] = {n};
    const size_t other[] = {n + 1};
    if (!ParseNumberList(kFlag, text, counts).ok()) v.Break("count check refused its own count");
    if (ParseNumberList(kFlag, text, other).ok()) v.Break("count check accepted a wrong count");
    const absl::StatusOr<std::vector<double>> back = ParseNumberList(kFlag, Numbers(*numbers));
    if (!back.ok() || *back != *numbers) v.Break("numbers do not write back (%.17g)");
  }

  const absl::StatusOr<Interval> interval = ParseInterval(kFlag, text);
  if (Accepted(interval, &v)) {
    v.accepted = true;
    if (!(interval->lo <= interval->hi)) v.Break("ParseInterval accepted lo > hi");
    if (!numbers.ok() || numbers->size() != 2 || (*numbers)[0] != interval->lo ||
        (*numbers)[1] != interval->hi) {
      v.Break("ParseInterval accepted what is not a list of two numbers lo, hi");
    }
  } else if (numbers.ok() && numbers->size() == 2 && (*numbers)[0] <= (*numbers)[1]) {
    v.Break("ParseInterval refused two numbers lo <= hi");
  }

  const absl::StatusOr<std::vector<int64_t>> ints = ParseIntList(kFlag, text);
  if (Accepted(ints, &v)) {
    v.accepted = true;
    if (!numbers.ok() || numbers->size() != ints->size()) {
      v.Break("ParseIntList accepted what ParseNumberList refuses");
    }
    const absl::StatusOr<std::vector<int64_t>> back = ParseIntList(kFlag, absl::StrJoin(*ints, ","));
    if (!back.ok() || *back != *ints) v.Break("integers do not write back");
    IntRange range{1, 1000, "the fuzz range"};
    bool all_in = true;
    for (int64_t i : *ints) all_in &= i >= range.min && i <= range.max;
    const absl::StatusOr<std::vector<int64_t>> ranged = ParseIntList(kFlag, text, range);
    if (ranged.ok() != all_in || (ranged.ok() && *ranged != *ints)) {
      v.Break("ParseIntList's range check disagrees with the values");
    }
    if (!ranged.ok()) CheckRefusalNames(ranged.status().message(), kName, &v);
  }

  const absl::StatusOr<std::vector<std::string>> names = ParseNameList(kFlag, text);
  if (Accepted(names, &v)) {
    v.accepted = true;
    std::set<std::string> seen;
    for (const std::string& s : *names) {
      if (s.empty()) v.Break("ParseNameList accepted an empty name");
      for (char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
        if (!ok) v.Break("ParseNameList accepted a name with a character outside the grammar");
      }
      if (!seen.insert(s).second) v.Break("ParseNameList accepted a name twice");
    }
    const absl::StatusOr<std::vector<std::string>> back =
        ParseNameList(kFlag, absl::StrJoin(*names, ","));
    if (!back.ok() || *back != *names) v.Break("names do not write back");
  }

  const absl::StatusOr<Shard> shard = ParseShard(kFlag, text);
  if (Accepted(shard, &v)) {
    v.accepted = true;
    if (!(shard->index >= 0 && shard->index < shard->count)) v.Break("ParseShard accepted i >= n");
    const absl::StatusOr<Shard> back =
        ParseShard(kFlag, absl::StrCat(shard->index, "/", shard->count));
    if (!back.ok() || back->index != shard->index || back->count != shard->count) {
      v.Break("shard does not write back");
    }
  }
  return v;
}

}  // namespace fuzz
}  // namespace kinoplan

KINOPLAN_FUZZ_TARGET()
