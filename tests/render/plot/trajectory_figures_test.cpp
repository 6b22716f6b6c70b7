#include "render/plot/trajectory_figures.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace pdw::plot {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(HipHeightFigure, SamplesAndHeelStrikesAreSeparateBlocks) {
  const Figure f = hip_height_figure("hip_height", {{0, 0.1, 0.2}, {0.9, 0.91, 0.9}, {0.1}, {0.91}, {}}, FigureOptions{});
  EXPECT_EQ(f.data, "# index 0: t hip_height\n0 0.9\n0.1 0.91\n0.2 0.9\n\n\n"
                    "# index 1: heel strikes: t hip_height\n0.1 0.91\n");
  EXPECT_THAT(f.script, HasSubstr("title 'heel strike (1)'"));
  EXPECT_THAT(f.script, HasSubstr("set xlabel 'time'"));
  const Figure g = hip_height_figure("h", {{0}, {0.9}, {}, {}, {}}, FigureOptions{});
  EXPECT_THAT(g.script, Not(HasSubstr("heel strike")));
  EXPECT_THROW(hip_height_figure("h", {{0, 1}, {0.9}, {}, {}, {}}, FigureOptions{}), std::invalid_argument);
}

TEST(PhasePortraitFigure, SplitsEachCurveAtTheCycleStartAndJoinsTheParts) {
  PhasePortraitData d{"Phase", {0, 1, 2, 3}, {{"knee 0", {0, 1, 2, 3}, {10, 11, 12, 13}}}, 1.5};
  const Figure f = phase_portrait_figure("phase_knees", d, FigureOptions{});
  // Samples before t = 1.5 are the transient; the limit cycle starts from the last of them.
  EXPECT_EQ(f.data, "# index 0: knee 0 transient: angle rate\n0 10\n1 11\n\n\n"
                    "# index 1: knee 0 limit cycle: angle rate\n1 11\n2 12\n3 13\n");
  EXPECT_THAT(f.script, HasSubstr("title 'knee 0, transient'"));
  EXPECT_THAT(f.script, HasSubstr("title 'knee 0, after the transient'"));
}

TEST(PhasePortraitFigure, WithoutCycleStartEveryCurveIsOneBoldBlock) {
  PhasePortraitData d{"P", {0, 1}, {{"hip", {0, 1}, {2, 3}}, {"b", {4, 5}, {6, 7}}}, std::nullopt};
  const Figure f = phase_portrait_figure("p", d, FigureOptions{});
  EXPECT_EQ(f.data, "# index 0: hip: angle rate\n0 2\n1 3\n\n\n# index 1: b: angle rate\n4 6\n5 7\n");
  EXPECT_THAT(f.script, HasSubstr("linewidth 2 linecolor rgb '#3182bd' title 'hip'"));
  EXPECT_THAT(f.script, HasSubstr("linewidth 2 linecolor rgb '#e6550d' title 'b'"));
  d.curves[1].rate.pop_back();
  EXPECT_THROW(phase_portrait_figure("p", d, FigureOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::plot
