#include "tools/flag_values.h"

#include <cmath>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string Message(const absl::Status& s) { return std::string(s.message()); }

TEST(FlagValuesTest, NumberListReadsNumbersPiAndWhitespace) {
  absl::StatusOr<std::vector<double>> v = ParseNumberList("from", " 1, -2.5 ,1e3,pi,-pi ");
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_THAT(*v, ElementsAre(1.0, -2.5, 1000.0, M_PI, -M_PI));
}

TEST(FlagValuesTest, NumberListRefusalsNameTheFlagAndThePiece) {
  const size_t four[] = {4};
  EXPECT_EQ(Message(ParseNumberList("from", "a,0,0,0", four).status()),
            "--from: 'a' is not a number");
  EXPECT_EQ(Message(ParseNumberList("from", "nan,0,0,0", four).status()),
            "--from: 'nan' is not finite");
  EXPECT_EQ(Message(ParseNumberList("to", "1e400", four).status()),
            "--to: '1e400' is not finite");
  EXPECT_EQ(Message(ParseNumberList("from", "0,,0,0", four).status()),
            "--from: entry 2 is empty (in '0,,0,0')");
  EXPECT_EQ(Message(ParseNumberList("from", "", four).status()), "--from: empty");
  EXPECT_EQ(Message(ParseNumberList("from", "0,0,0", four).status()),
            "--from: expected 4 comma-separated numbers, got 3 ('0,0,0')");
  const size_t two_or_four[] = {2, 4};
  EXPECT_THAT(Message(ParseNumberList("to", "1", two_or_four).status()),
              HasSubstr("expected 2 or 4 comma-separated numbers, got 1"));
  EXPECT_TRUE(ParseNumberList("to", "1,2", two_or_four).ok());
}

TEST(FlagValuesTest, LongPiecesAreQuotedShort) {
  const std::string junk(1000, 'x');
  const std::string m = Message(ParseNumberList("from", junk).status());
  EXPECT_THAT(m, StartsWith("--from: '" + std::string(40, 'x') + "...'"));
  EXPECT_LT(m.size(), 100u);
}

TEST(FlagValuesTest, IntListChecksTheRangeAndSaysWhy) {
  absl::StatusOr<std::vector<int64_t>> v = ParseIntList("samples_list", "250, 500,+1000");
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_THAT(*v, ElementsAre(250, 500, 1000));
  const IntRange positive{1, 5000000, "the memory budget"};
  EXPECT_EQ(Message(ParseIntList("samples_list", "250,0", positive).status()),
            "--samples_list: '0': must be >= 1");
  EXPECT_EQ(Message(ParseIntList("samples_list", "6000000", positive).status()),
            "--samples_list: '6000000': must be <= 5000000 (the memory budget)");
  EXPECT_EQ(Message(ParseIntList("samples_list", "2.5", positive).status()),
            "--samples_list: '2.5' is not an integer");
  EXPECT_EQ(Message(ParseIntList("n", "99999999999999999999").status()),
            "--n: '99999999999999999999' is not an integer");
}

TEST(FlagValuesTest, NameListRefusesOddCharactersAndRepeats) {
  absl::StatusOr<std::vector<std::string>> v = ParseNameList("planners", "fmt_pff, fmt");
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_THAT(*v, ElementsAre("fmt_pff", "fmt"));
  EXPECT_EQ(Message(ParseNameList("planners", "fmt,fmt").status()),
            "--planners: 'fmt' is listed twice");
  EXPECT_THAT(Message(ParseNameList("planners", "fmt pff").status()),
              StartsWith("--planners: 'fmt pff' is not a name"));
  EXPECT_EQ(Message(ParseNameList("planners", "fmt,").status()),
            "--planners: entry 2 is empty (in 'fmt,')");
}

TEST(FlagValuesTest, IntervalIsTwoOrderedNumbers) {
  absl::StatusOr<Interval> r = ParseInterval("theta_range", "-pi,pi");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->lo, -M_PI);
  EXPECT_EQ(r->hi, M_PI);
  ASSERT_TRUE(ParseInterval("x_range", "2,2").ok());
  EXPECT_EQ(Message(ParseInterval("x_range", "3,1").status()),
            "--x_range: expected lo,hi with lo <= hi, got '3,1'");
  EXPECT_EQ(Message(ParseInterval("x_range", "1,2,3").status()),
            "--x_range: expected lo,hi with lo <= hi, got '1,2,3'");
  EXPECT_EQ(Message(ParseInterval("x_range", "1,inf").status()), "--x_range: 'inf' is not finite");
}

TEST(FlagValuesTest, ShardIsIndexOfCount) {
  absl::StatusOr<Shard> s = ParseShard("shard", "2/3");
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 3);
  for (const char* bad : {"3/3", "-1/3", "0/0", "1", "1/2/3", "a/2", ""}) {
    EXPECT_EQ(Message(ParseShard("shard", bad).status()),
              std::string("--shard: expected i/n with 0 <= i < n, got '") + bad + "'")
        << bad;
  }
}

}  // namespace
}  // namespace kinoplan
