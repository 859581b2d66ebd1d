#include "tools/flag_values.h"

#include <cmath>
#include <set>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"

namespace kinoplan {
namespace {

constexpr size_t kMaxQuoted = 40;

// 'piece' for a message, at most kMaxQuoted characters of it.
std::string Quote(absl::string_view piece) {
  if (piece.size() <= kMaxQuoted) return absl::StrCat("'", piece, "'");
  return absl::StrCat("'", piece.substr(0, kMaxQuoted), "...'");
}

absl::Status Error(absl::string_view flag, absl::string_view reason) {
  return absl::InvalidArgumentError(absl::StrCat("--", flag, ": ", reason));
}

// The stripped pieces of a comma-separated list, none empty.
absl::StatusOr<std::vector<absl::string_view>> Pieces(absl::string_view flag,
                                                      absl::string_view text) {
  if (absl::StripAsciiWhitespace(text).empty()) return Error(flag, "empty");
  std::vector<absl::string_view> out;
  size_t index = 0;
  for (absl::string_view piece : absl::StrSplit(text, ',')) {
    piece = absl::StripAsciiWhitespace(piece);
    ++index;
    if (piece.empty()) {
      return Error(flag, absl::StrCat("entry ", index, " is empty (in ", Quote(text), ")"));
    }
    out.push_back(piece);
  }
  return out;
}

bool IsNameChar(char c) {
  return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
}

}  // namespace

absl::StatusOr<double> ParseNumberValue(absl::string_view flag, absl::string_view text) {
  const absl::string_view s = absl::StripAsciiWhitespace(text);
  if (s == "pi") return M_PI;
  if (s == "-pi") return -M_PI;
  double v = 0.0;
  if (s.empty() || !absl::SimpleAtod(s, &v)) {
    return Error(flag, absl::StrCat(Quote(s), " is not a number"));
  }
  if (!std::isfinite(v)) return Error(flag, absl::StrCat(Quote(s), " is not finite"));
  return v;
}

absl::StatusOr<std::vector<double>> ParseNumberList(absl::string_view flag,
                                                    absl::string_view text,
                                                    absl::Span<const size_t> counts) {
  absl::StatusOr<std::vector<absl::string_view>> pieces = Pieces(flag, text);
  if (!pieces.ok()) return pieces.status();
  std::vector<double> out;
  out.reserve(pieces->size());
  for (absl::string_view piece : *pieces) {
    absl::StatusOr<double> v = ParseNumberValue(flag, piece);
    if (!v.ok()) return v.status();
    out.push_back(*v);
  }
  bool count_ok = counts.empty();
  for (size_t c : counts) count_ok |= out.size() == c;
  if (!count_ok) {
    return Error(flag, absl::StrCat("expected ", absl::StrJoin(counts, " or "),
                                    " comma-separated numbers, got ", out.size(), " (",
                                    Quote(text), ")"));
  }
  return out;
}

absl::StatusOr<std::vector<int64_t>> ParseIntList(absl::string_view flag, absl::string_view text,
                                                  const IntRange& range) {
  absl::StatusOr<std::vector<absl::string_view>> pieces = Pieces(flag, text);
  if (!pieces.ok()) return pieces.status();
  std::vector<int64_t> out;
  out.reserve(pieces->size());
  for (absl::string_view piece : *pieces) {
    int64_t v = 0;
    if (!absl::SimpleAtoi(piece, &v)) {
      return Error(flag, absl::StrCat(Quote(piece), " is not an integer"));
    }
    if (v < range.min) {
      return Error(flag, absl::StrCat(Quote(piece), ": must be >= ", range.min));
    }
    if (v > range.max) {
      return Error(flag, absl::StrCat(Quote(piece), ": must be <= ", range.max,
                                      range.why_max.empty() ? "" : " (",
                                      range.why_max, range.why_max.empty() ? "" : ")"));
    }
    out.push_back(v);
  }
  return out;
}

absl::StatusOr<std::vector<std::string>> ParseNameList(absl::string_view flag,
                                                       absl::string_view text) {
  absl::StatusOr<std::vector<absl::string_view>> pieces = Pieces(flag, text);
  if (!pieces.ok()) return pieces.status();
  std::vector<std::string> out;
  std::set<absl::string_view> seen;
  for (absl::string_view piece : *pieces) {
    for (char c : piece) {
      if (!IsNameChar(c)) {
        return Error(flag, absl::StrCat(Quote(piece),
                                        " is not a name (letters, digits, '_', '-', '.')"));
      }
    }
    if (!seen.insert(piece).second) {
      return Error(flag, absl::StrCat(Quote(piece), " is listed twice"));
    }
    out.emplace_back(piece);
  }
  return out;
}

absl::StatusOr<Interval> ParseInterval(absl::string_view flag, absl::string_view text) {
  const std::string expected = absl::StrCat("expected lo,hi with lo <= hi, got ", Quote(text));
  absl::StatusOr<std::vector<absl::string_view>> pieces = Pieces(flag, text);
  if (!pieces.ok()) return pieces.status();
  if (pieces->size() != 2) return Error(flag, expected);
  absl::StatusOr<double> lo = ParseNumberValue(flag, (*pieces)[0]);
  if (!lo.ok()) return lo.status();
  absl::StatusOr<double> hi = ParseNumberValue(flag, (*pieces)[1]);
  if (!hi.ok()) return hi.status();
  if (!(*lo <= *hi)) return Error(flag, expected);
  return Interval{*lo, *hi};
}

absl::StatusOr<Shard> ParseShard(absl::string_view flag, absl::string_view text) {
  const std::vector<absl::string_view> p = absl::StrSplit(text, '/');
  Shard s;
  if (p.size() != 2 || !absl::SimpleAtoi(p[0], &s.index) || !absl::SimpleAtoi(p[1], &s.count) ||
      s.count < 1 || s.index < 0 || s.index >= s.count) {
    return Error(flag, absl::StrCat("expected i/n with 0 <= i < n, got ", Quote(text)));
  }
  return s;
}

}  // namespace kinoplan
