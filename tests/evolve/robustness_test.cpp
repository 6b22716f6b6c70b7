#include "evolve/robustness.hpp"

#include <gtest/gtest.h>

#include "io/walker_file.hpp"

namespace pdw::evolve {
namespace {

TEST(Robustness, TheTable1WalkerFailsEveryVariant) {
  RobustnessSettings r;
  r.required_steps = 10;
  const RobustnessCheck report = check_robustness(Walker{}, SimSettings{}, r);
  EXPECT_FALSE(report.passed);
  EXPECT_EQ(report.nominal_steps, 2);
  EXPECT_EQ(report.variants.size(), 6u);  // nominal, genes ±, slope ±, second dt
}

TEST(Robustness, AShippedWalkerPasses) {
  const auto f = io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.05-push.json");
  RobustnessSettings r;
  r.required_steps = 12;
  r.second_dt = 0.002;
  const RobustnessCheck report = check_robustness(f.walker, SimSettings{}, r);
  EXPECT_TRUE(report.passed);
  for (const auto& v : report.variants) EXPECT_EQ(v.steps, 12) << v.name;
}

TEST(Robustness, TwoThreadsGiveTheReportOfOne) {
  const auto f = io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/counterexamples/paper-table1.json");
  RobustnessSettings r;
  r.required_steps = 3;
  r.second_dt = 0.002;
  const RobustnessCheck one = check_robustness(f.walker, SimSettings{}, r, 1);
  const RobustnessCheck two = check_robustness(f.walker, SimSettings{}, r, 2);
  ASSERT_EQ(one.variants.size(), two.variants.size());
  EXPECT_EQ(one.variants[0].name, "nominal");
  EXPECT_EQ(one.variants.back().name, "dt 0.002");  // listed in a fixed order, whatever ran first
  for (std::size_t i = 0; i < one.variants.size(); ++i) {
    EXPECT_EQ(one.variants[i].name, two.variants[i].name);
    EXPECT_EQ(one.variants[i].steps, two.variants[i].steps) << one.variants[i].name;
    EXPECT_EQ(one.variants[i].outcome, two.variants[i].outcome) << one.variants[i].name;
  }
  EXPECT_EQ(one.passed, two.passed);
}

}  // namespace
}  // namespace pdw::evolve
