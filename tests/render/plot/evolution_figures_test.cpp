#include "render/plot/evolution_figures.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace pdw::plot {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(StageBoundaries, FallBetweenGenerationsWhereTheStageChanges) {
  const auto b = stage_boundaries({0, 1, 2, 3, 4}, {"1", "1", "2", "2", "3 'long'"});
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].at, 1.5);
  EXPECT_EQ(b[0].stage, "2");
  EXPECT_EQ(b[1].at, 3.5);
  EXPECT_EQ(b[1].stage, "3 'long'");
  EXPECT_TRUE(stage_boundaries({0, 1}, {"1", "1"}).empty());
  EXPECT_TRUE(stage_boundaries({0, 1}, {}).empty());
}

TEST(GenerationFigure, OneBlockPerCurveAndALineAtEachStageBoundary) {
  GenerationData d{"Fitness", "fitness", {0, 1, 2}, {"a", "a", "b&c"},
                   {{"best", {1, 2, 3}}, {"mean", {0.5, 1, 1.5}}}};
  const Figure f = generation_figure("evolution_fitness", d, FigureOptions{});
  EXPECT_EQ(f.data, "# index 0: generation best\n0 1\n1 2\n2 3\n\n\n"
                    "# index 1: generation mean\n0 0.5\n1 1\n2 1.5\n");
  EXPECT_THAT(f.script, HasSubstr("set label 1 'stage a' at 0, graph 0.96"));
  EXPECT_THAT(f.script, HasSubstr("set arrow 2 from 1.5, graph 0 to 1.5, graph 1 nohead"));
  // The next label one row down, so that stages a few generations apart do not print over each other.
  EXPECT_THAT(f.script, HasSubstr("set label 2 'stage b&c' at 1.5, graph 0.9 "));
  EXPECT_THAT(f.script, HasSubstr("title 'best'"));
  EXPECT_THAT(f.script, HasSubstr("title 'mean'"));
  EXPECT_THAT(f.script, HasSubstr("set key outside right top"));
}

TEST(GenerationFigure, WithoutStagesNoBoundaries) {
  GenerationData d{"Steps", "steps", {0, 1}, {}, {{"best walker", {3, 4}}}};
  const Figure f = generation_figure("s", d, FigureOptions{});
  EXPECT_THAT(f.script, Not(HasSubstr("set arrow")));
  EXPECT_THAT(f.script, Not(HasSubstr("stage")));
  EXPECT_THAT(f.script, HasSubstr("unset key\n"));  // one curve: the y label names it
  d.curves[0].values.push_back(5);
  EXPECT_THROW(generation_figure("s", d, FigureOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::plot
