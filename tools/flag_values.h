// The values of the tools' list and number flags (`--from=0,0,1,0`,
// `--samples_list=250,500`, `--planners=fmt_pff,fmt`, `--x_range=-pi,pi`,
// `--shard=0/4`, `--controller_hidden=64,64`): parsed here, once, for every
// tool. absl's flag types parse the scalar flags (int, double, bool); these
// are the string flags whose value has structure.
//
//   absl::StatusOr<std::vector<double>> from = ParseNumberList("from", text, {4});
//   if (!from.ok()) return BadInput(from.status().message());
//   // "--from: expected 4 comma-separated numbers, got 3 ('0,0,1')"
//   absl::StatusOr<std::vector<int64_t>> n =
//       ParseIntList("samples_list", text, {.min = 1, .max = kMaxPlannerSamples});
//   absl::StatusOr<std::vector<std::string>> p = ParseNameList("planners", text);
//   absl::StatusOr<Interval> x = ParseInterval("x_range", "-pi,pi");
//   absl::StatusOr<Shard> s = ParseShard("shard", "0/4");
//
// The grammar (the same in every tool):
//  - a list is pieces separated by ','; ASCII whitespace around a piece is
//    ignored; an empty piece ("1,,2", "", "1,") is refused;
//  - a number is what absl::SimpleAtod reads ("1", "-2.5", "1e3"), finite
//    ("nan", "inf", "1e400" are refused), or "pi" / "-pi";
//  - an integer is what absl::SimpleAtoi reads into an int64_t (decimal,
//    optional sign), within the caller's [min, max];
//  - a name is a non-empty piece of letters, digits, '_', '-' and '.';
//    a name listed twice is refused.
// Every refusal is InvalidArgument "--<flag>: <reason>", quoting the
// offending piece (at most 40 characters of it, then "..."), e.g.
//   "--samples_list: 'x' is not an integer"
//   "--x_range: expected lo,hi with lo <= hi, got '3,1'"
// Never crashes, never allocates beyond O(size of the text) (fuzzed:
// tools/fuzz/flag_values_fuzzer.cc).
#ifndef KINOPLAN_TOOLS_FLAG_VALUES_H_
#define KINOPLAN_TOOLS_FLAG_VALUES_H_

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace kinoplan {

// One number (see the grammar above).
absl::StatusOr<double> ParseNumberValue(absl::string_view flag, absl::string_view text);

// Comma-separated numbers; their count must be one of `counts` (empty: any).
absl::StatusOr<std::vector<double>> ParseNumberList(absl::string_view flag,
                                                    absl::string_view text,
                                                    absl::Span<const size_t> counts = {});

struct IntRange {
  int64_t min = std::numeric_limits<int64_t>::min();
  int64_t max = std::numeric_limits<int64_t>::max();
  // Appended to an out-of-range refusal, e.g. "the memory budget, README
  // \"Reliability\"".
  std::string why_max;
};

// Comma-separated integers, each in [range.min, range.max].
absl::StatusOr<std::vector<int64_t>> ParseIntList(absl::string_view flag, absl::string_view text,
                                                  const IntRange& range = {});

// Comma-separated names (see the grammar above), none twice.
absl::StatusOr<std::vector<std::string>> ParseNameList(absl::string_view flag,
                                                       absl::string_view text);

struct Interval {
  double lo = 0.0, hi = 0.0;
};
// "lo,hi": two numbers with lo <= hi.
absl::StatusOr<Interval> ParseInterval(absl::string_view flag, absl::string_view text);

struct Shard {
  int index = 0, count = 1;
};
// "i/n": two integers with 0 <= i < n.
absl::StatusOr<Shard> ParseShard(absl::string_view flag, absl::string_view text);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_FLAG_VALUES_H_
