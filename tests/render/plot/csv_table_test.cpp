#include "render/plot/csv_table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace pdw::plot {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CsvError& e) {
    return e.what();
  }
  return "(no CsvError)";
}

TEST(CsvTable, ReadsColumnsByHeaderNameInAnyOrder) {
  const auto t = CsvTable::parse("b,a,kind\n1,2,heel_strike\n\n3.5,-4e-3,toe_off\r\n", "x.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.numbers("a"), (std::vector<double>{2, -4e-3}));
  EXPECT_EQ(t.numbers("b"), (std::vector<double>{1, 3.5}));
  EXPECT_EQ(t.strings("kind"), (std::vector<std::string>{"heel_strike", "toe_off"}));
  EXPECT_TRUE(t.has("kind"));
  EXPECT_FALSE(t.has("c"));
}

TEST(CsvTable, QuotedFieldsMayHoldCommasAndQuotes) {
  const auto t = CsvTable::parse("name,v\n\"a, \"\"b\"\"\",1\n", "q.csv");
  EXPECT_EQ(t.strings("name"), (std::vector<std::string>{"a, \"b\""}));
}

TEST(CsvTable, QuotedFieldsMayHoldLineBreaksAsRfc4180Allows) {
  // evolution.csv of a stage named "walk\nfast" (src/io's csv_field quotes it): one record over
  // two lines, and the rows after it keep their own line numbers.
  const auto t = CsvTable::parse("generation,stage_name,best\n0,\"walk\nfast\",1\r\n1,\"a\r\nb\",2\n2,x,y\n", "e.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.strings("stage_name"), (std::vector<std::string>{"walk\nfast", "a\r\nb", "x"}));
  EXPECT_EQ(t.numbers("generation"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(error_of([&] { t.numbers("best"); }), "e.csv:6: column 'best' (field 3): 'y' is not a number");
  EXPECT_EQ(error_of([] { CsvTable::parse("a,b\n\"x\ny\",1,2\n", "r.csv"); }), "r.csv:2: 3 fields, but the header has 2");
}

TEST(CsvTable, NonNumberNamesFileLineAndColumn) {
  const auto t = CsvTable::parse("t,hip_z\n0,1\n\n0.1,abc\n", "dir/trajectory.csv");
  const std::string e = error_of([&] { t.numbers("hip_z"); });
  EXPECT_THAT(e, HasSubstr("dir/trajectory.csv:4:"));
  EXPECT_THAT(e, HasSubstr("column 'hip_z' (field 2)"));
  EXPECT_THAT(e, HasSubstr("'abc'"));
  EXPECT_THAT(error_of([&] { CsvTable::parse("a\n\n", "e.csv").numbers("a"); }), HasSubstr("(no CsvError)"));
  EXPECT_THAT(error_of([&] { CsvTable::parse("a\n1x\n", "e.csv").numbers("a"); }), HasSubstr("e.csv:2:"));
  EXPECT_THAT(error_of([&] { CsvTable::parse("a\n\n", "e.csv").numbers("b"); }),
              HasSubstr("e.csv: no column 'b'"));
}

TEST(CsvTable, EmptyCellIsNotANumber) {
  const auto t = CsvTable::parse("a,b\n1,\n", "e.csv");
  EXPECT_THAT(error_of([&] { t.numbers("b"); }), HasSubstr("e.csv:2: column 'b' (field 2): '' is not a number"));
}

TEST(CsvTable, RaggedRowNamesFileAndLine) {
  const std::string e = error_of([] { CsvTable::parse("a,b,c\n1,2,3\n1,2\n", "r.csv"); });
  EXPECT_EQ(e, "r.csv:3: 2 fields, but the header has 3");
}

TEST(CsvTable, BadHeadersAreErrors) {
  EXPECT_EQ(error_of([] { CsvTable::parse("", "h.csv"); }), "h.csv: empty file, expected a header line");
  EXPECT_EQ(error_of([] { CsvTable::parse("a,,b\n", "h.csv"); }), "h.csv:1: header field 2 is empty");
  EXPECT_EQ(error_of([] { CsvTable::parse("a,b,a\n", "h.csv"); }), "h.csv:1: header names column 'a' twice");
  EXPECT_THAT(error_of([] { CsvTable::parse("a\n\"open\n", "h.csv"); }), HasSubstr("h.csv:2: unterminated"));
}

TEST(CsvTable, ExtremeNumbersAndNaNParse) {
  // printf("%.17g") writes non-finite values as nan, -nan, inf, -inf.
  const auto t = CsvTable::parse("a\n1e-400\n+2\nnan\n-nan\n-inf\n", "n.csv");
  const auto v = t.numbers("a");
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 2.0);
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_TRUE(std::isnan(v[3]));
  EXPECT_EQ(v[4], -INFINITY);
}

}  // namespace
}  // namespace pdw::plot
