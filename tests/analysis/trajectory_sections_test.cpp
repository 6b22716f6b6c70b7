// Sections of a sampled trajectory where an event fires: crossings interpolated between samples
// (exact for a trajectory linear between samples), switches at the first sample after, the event
// parsed or refused with what was expected, and an event that never fires named with its range.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/trajectory_sections.hpp"

namespace pdw::analysis {
namespace {

DataTable circle(double dt, int samples) {
  DataTable t;
  t.source = "circle.csv";
  t.columns = {"time", "x", "y", "contact"};
  for (int i = 0; i < samples; ++i) {
    const double time = i * dt;
    t.values.insert(t.values.end(), {time, std::sin(time), std::cos(time), std::fmod(time, 2 * M_PI) < M_PI ? 1.0 : 0.0});
  }
  return t;
}

TEST(TrajectorySections, CrossingIsInterpolatedBetweenSamples) {
  DataTable t;
  t.columns = {"time", "x", "v"};
  t.values = {0.0, -1.0, 2.0, 1.0, 1.0, 4.0, 2.0, 0.0, 6.0, 3.0, -1.0, 8.0, 4.0, 1.0, 10.0};
  const auto s = sections_from_trajectory(t, parse_section_event("x crosses 0.5 up"));
  ASSERT_EQ(s.sections.size(), 2u);
  EXPECT_EQ(s.coordinates, std::vector<std::string>{"v"});  // the event column is left out
  EXPECT_DOUBLE_EQ(s.heel_strike_times[0], 0.75);
  EXPECT_DOUBLE_EQ(s.sections[0](0), 3.5);
  EXPECT_DOUBLE_EQ(s.heel_strike_times[1], 3.75);
  EXPECT_DOUBLE_EQ(s.sections[1](0), 9.5);
  EXPECT_EQ(sections_from_trajectory(t, parse_section_event("x crosses 0.5 down")).sections.size(), 1u);
  EXPECT_EQ(sections_from_trajectory(t, parse_section_event("x crosses 0.5")).sections.size(), 3u);
}

TEST(TrajectorySections, CircleCrossingsAreAtWholeTurns) {
  const auto s = sections_from_trajectory(circle(0.01, 8000), parse_section_event("x crosses 0 up"), {"y"});
  ASSERT_EQ(s.sections.size(), 12u);  // t = 2 pi k, k = 1..12 (t = 0 starts on it, not a crossing)
  for (std::size_t k = 0; k < s.sections.size(); ++k) {
    EXPECT_NEAR(s.heel_strike_times[k], 2 * M_PI * (k + 1), 2e-6);  // linear interpolation: O(dt^3) for sin at 0
    EXPECT_NEAR(s.sections[k](0), 1.0, 2e-5);                        // cos between samples: O(dt^2 / 8)
  }
}

TEST(TrajectorySections, SwitchTakesTheFirstSampleAfter) {
  const auto t = circle(0.01, 2000);
  const auto s = sections_from_trajectory(t, parse_section_event("contact switches up"), {"x"});
  ASSERT_EQ(s.sections.size(), 3u);
  const double first_after = std::ceil(2 * M_PI / 0.01) * 0.01;
  EXPECT_NEAR(s.heel_strike_times[0], first_after, 1e-12);
  EXPECT_DOUBLE_EQ(s.sections[0](0), std::sin(s.heel_strike_times[0]));
}

TEST(TrajectorySections, EventThatNeverFiresIsAnError) {
  try {
    sections_from_trajectory(circle(0.01, 500), parse_section_event("x crosses 2 up"));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "circle.csv: the event 'x crosses 2 up' never fires in 500 samples ('x' ranges over [-0.999997, 1])");
  }
}

TEST(TrajectorySections, BadEventsSayWhatIsExpected) {
  const std::string expected = " (expected \"COLUMN crosses VALUE [up|down]\" or \"COLUMN switches [up|down]\")";
  auto message = [](const std::string& text) {
    try {
      parse_section_event(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("x"), "event 'x': too few words" + expected);
  EXPECT_EQ(message("x crosses"), "event 'x crosses': no VALUE after 'crosses'" + expected);
  EXPECT_EQ(message("x crosses nan"), "event 'x crosses nan': 'nan' is not a finite number" + expected);
  EXPECT_EQ(message("x crosses 1e"), "event 'x crosses 1e': '1e' is not a finite number" + expected);
  EXPECT_EQ(message("x passes 1"), "event 'x passes 1': 'passes' is neither 'crosses' nor 'switches'" + expected);
  EXPECT_EQ(message("x crosses 1 sideways"), "event 'x crosses 1 sideways': 'sideways' is neither 'up' nor 'down'" + expected);
  EXPECT_EQ(message("x switches up now"), "event 'x switches up now': unexpected 'now'" + expected);
  const auto e = parse_section_event("  hip_angle   crosses -0.25 down ");
  EXPECT_EQ(e.text(), "hip_angle crosses -0.25 down");
  EXPECT_THROW(sections_from_trajectory(circle(0.01, 100), parse_section_event("z crosses 0")), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::analysis
