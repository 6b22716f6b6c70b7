#include "render/plot/gnuplot_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace pdw::plot {
namespace {

TEST(Quoted, DoublesSingleQuotesAndKeepsEverythingElseLiteral) {
  EXPECT_EQ(single_quoted(""), "''");
  EXPECT_EQ(single_quoted("plain"), "'plain'");
  EXPECT_EQ(single_quoted("it's"), "'it''s'");
  EXPECT_EQ(single_quoted("''"), "''''''");
  // Backslash, @macro, `command`, enhanced-text markup and double quotes are all literal inside '...'.
  EXPECT_EQ(single_quoted(R"(a\b @x `ls` ^_&{}~ "q")"), R"('a\b @x `ls` ^_&{}~ "q"')");
}

TEST(Quoted, ControlCharactersBecomeSpacesSoACommandStaysOneLine) {
  EXPECT_EQ(single_quoted("two\nlines\tand\r"), "'two lines and '");
}

TEST(Quoted, Utf8PassesThrough) { EXPECT_EQ(single_quoted("θ'"), "'θ'''"); }

TEST(Number, RoundTripsAndWritesNonFiniteAsNaN) {
  for (double v : {0.0, -0.0, 0.1, 1.0 / 3.0, 6.02214076e23, -1e-300, 0.5500000000000001}) {
    EXPECT_EQ(std::stod(number(v)), v) << number(v);
  }
  EXPECT_EQ(number(0.25), "0.25");
  EXPECT_EQ(number(std::numeric_limits<double>::quiet_NaN()), "NaN");
  EXPECT_EQ(number(std::numeric_limits<double>::infinity()), "NaN");
  EXPECT_EQ(number(-std::numeric_limits<double>::infinity()), "NaN");
}

TEST(FileStem, KeepsSafeCharactersAndCollapsesTheRest) {
  EXPECT_EQ(file_stem("theta"), "theta");
  EXPECT_EQ(file_stem("knee_0-rate"), "knee_0-rate");
  EXPECT_EQ(file_stem("theta'"), "theta_prime");
  EXPECT_EQ(file_stem("a b/../c"), "a_b_c");
  EXPECT_EQ(file_stem("θ"), "_");
  EXPECT_EQ(file_stem(""), "_");
}

}  // namespace
}  // namespace pdw::plot
