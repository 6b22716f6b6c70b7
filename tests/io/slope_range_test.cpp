// --slopes as users write it: every accepted form gives the exact slopes, every bad one an error
// that quotes the text, names the bad part and says what was expected.
#include "io/slope_range.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace pdw::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string range_error_of(const std::string& text) {
  try {
    parse_slope_range(text);
  } catch (const SlopeRangeError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SlopeRange, StartEndStepIncludesTheEndAndPrintsAsWritten) {
  const SlopeRange r = parse_slope_range("0.009:0.0195:0.00005");
  ASSERT_EQ(r.slopes.size(), 211u);
  EXPECT_EQ(r.slopes.front(), 0.009);
  EXPECT_EQ(r.slopes[201], 0.01905);  // 0.009 + 201 x 5e-5, not 0.019049999999999997
  EXPECT_EQ(r.slopes.back(), 0.0195);
  EXPECT_EQ(r.step, 0.00005);
  EXPECT_TRUE(std::is_sorted(r.slopes.begin(), r.slopes.end()));
  // An end off the grid is not passed.
  EXPECT_THAT(parse_slope_range("0.1:0.35:0.1").slopes, ElementsAre(0.1, 0.2, 0.3));
  EXPECT_THAT(parse_slope_range(" 0.1 : 0.1 : 0.01 ").slopes, ElementsAre(0.1));
}

TEST(SlopeRange, CountListAndSingleSlope) {
  EXPECT_THAT(parse_slope_range("0.1:0.2:n3").slopes, ElementsAre(0.1, 0.15, 0.2));
  EXPECT_THAT(parse_slope_range("0.05:0.3:n1").slopes, ElementsAre(0.05));
  EXPECT_THAT(parse_slope_range("0.01,0.015,0.02").slopes, ElementsAre(0.01, 0.015, 0.02));
  EXPECT_EQ(parse_slope_range("0.01,0.015,0.025").step, 0.005);
  EXPECT_THAT(parse_slope_range("0.0125").slopes, ElementsAre(0.0125));
}

TEST(SlopeRange, BadTextIsAnErrorThatSaysWhatWasExpected) {
  EXPECT_THAT(range_error_of(""), HasSubstr("no slopes given"));
  EXPECT_THAT(range_error_of("0.01:0.02"), HasSubstr("a range needs three fields A:B:STEP, found 2"));
  EXPECT_THAT(range_error_of("0.01:x:0.001"), HasSubstr("the end B 'x' is not a finite number"));
  EXPECT_THAT(range_error_of("0.01:0.02:"), HasSubstr("the step STEP is empty"));
  EXPECT_THAT(range_error_of("0.01:0.02:0.001abc"), HasSubstr("'0.001abc' is not a finite number"));
  EXPECT_THAT(range_error_of("nan"), HasSubstr("'nan' is not a finite number"));
  EXPECT_THAT(range_error_of("0.01,0.01"), HasSubstr("must ascend strictly, but 0.01 follows 0.01"));
  EXPECT_THAT(range_error_of("0.01:0.02:nx"), HasSubstr("the count 'nx' is not a whole number"));
  EXPECT_THAT(range_error_of("0.01:0.02:n0"), HasSubstr("the count must be at least 1"));
  EXPECT_THAT(range_error_of("0.01:0.02:0.001"), HasSubstr("no error"));
  // Every message quotes the text and lists the forms.
  EXPECT_THAT(range_error_of("0.01:0.02"), HasSubstr("'0.01:0.02': "));
  EXPECT_THAT(range_error_of("0.01:0.02"), HasSubstr("(forms: A:B:STEP, A:B:nN, G, G1,G2,...)"));
}

TEST(SlopeRange, ReversedZeroOrNegativeStepAndTooManyAreErrors) {
  EXPECT_THAT(range_error_of("0.02:0.01:0.001"), HasSubstr("the end B = 0.01 is below the start A = 0.02, expected A <= B"));
  // start:step:end (seq's order) is recognised and the right spelling suggested.
  EXPECT_THAT(range_error_of("0.009:0.00005:0.0195"), HasSubstr("written as start:step:end? then use 0.009:0.0195:5e-05"));
  EXPECT_THAT(range_error_of("0.01:0.02:0"), HasSubstr("the step STEP = 0 must be > 0"));
  EXPECT_THAT(range_error_of("0.01:0.02:-0.001"), HasSubstr("the step STEP = -0.001 must be > 0"));
  EXPECT_THAT(range_error_of("0:1:1e-6"), HasSubstr("gives 1e+06 slopes, more than the limit of 100000"));
  EXPECT_THAT(range_error_of("0:1:1e-300"), HasSubstr("more than the limit of 100000"));
  EXPECT_THAT(range_error_of("0.1:0.1000000001:1e-12"), HasSubstr("below 1e-9 of the slopes themselves"));
  EXPECT_EQ(parse_slope_range("0:0.99999:0.00001").slopes.size(), 100000u);  // at the limit: accepted
  EXPECT_THAT(range_error_of("0:1:n100001"), HasSubstr("gives 100001 slopes"));
}

// 1e-320 was accepted as a subnormal, then the sweep reported "slope 0 on the way to
// 9.99989e-321"; and basin's --theta and --push grids said "slopes" of θ and push values.
TEST(SlopeRange, SubnormalNumbersAreRefusedAndOtherGridsSayValues) {
  EXPECT_THAT(range_error_of("1e-320"), HasSubstr("the slope '1e-320' is smaller than 2.2e-308, the least a double holds in full"));
  EXPECT_THAT(range_error_of("0:0.1:5e-324"), HasSubstr("the step STEP '5e-324' is smaller than 2.2e-308"));
  EXPECT_THAT(parse_slope_range("0,1e-300").slopes, ElementsAre(0.0, 1e-300));
  try {
    parse_slope_range("0:1:n200", 100, {"value", "values"});
    ADD_FAILURE() << "no error";
  } catch (const SlopeRangeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gives 200 values, more than the limit of 100"));
  }
  try {
    parse_slope_range("", 100, {"value", "values"});
    ADD_FAILURE() << "no error";
  } catch (const SlopeRangeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no values given"));
  }
}

}  // namespace
}  // namespace pdw::io
