// The frontier objective on a walker whose branch in slope is known (docs/sweep.md): the from-rest
// record walker evolved-stability-rest-slope0.12 walks period 2 at 0.12 (exact max |λ| 0.745,
// docs/certify.md), its period-2 gait doubles at 0.12185 and that at 0.12512, and from rest no
// gait of period <= 16 is walked at 0.125-0.1325 (the sweep's brute force).
#include <gtest/gtest.h>

#include "io/walker_file.hpp"
#include "search/frontier_objective.hpp"

namespace {

using namespace pdw;

Walker record_walker() {
  return io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/evolved-stability-rest-slope0.12.json").walker;
}

TEST(FrontierObjective, TheRecordWalkerReachesItsPeriodTwoGaitAtItsOwnSlope) {
  const search::GaitAtSlope g = search::gait_at_slope(record_walker(), 0.12, {});
  EXPECT_TRUE(g.reached) << g.failure;
  EXPECT_EQ(g.period, 2);
  EXPECT_NEAR(g.max_multiplier, 0.745, 0.005);
  EXPECT_NEAR(g.cost_of_transport, std::sin(0.12), 1e-6);  // a passive gait loses what it gains (docs/energetics)
}

TEST(FrontierObjective, TheRecordWalkersFrontierLiesBetweenItsOwnSlopeAndItsChaos) {
  const search::FrontierValue v = search::frontier_value(record_walker(), {});
  EXPECT_TRUE(v.reached);
  EXPECT_GE(v.score, 0.12);
  EXPECT_LT(v.score, 0.1325);
  EXPECT_EQ(v.score, v.top.slope + search::tie_break * (1.0 - v.top.max_multiplier));
  EXPECT_TRUE(v.top.reached);
}

TEST(FrontierObjective, AKnifeEdgeStartIsNotReachedWithTheStartPerturbed) {
  search::GaitCheckSettings perturbed;
  perturbed.start_perturbation = 0.05;  // θ 0.214 ± 0.05: starts the record walker does not walk from at 0.12
  const search::GaitAtSlope g = search::gait_at_slope(record_walker(), 0.12, perturbed);
  EXPECT_FALSE(g.reached);
  EXPECT_EQ(g.failure.rfind("knife-edge start: from theta ", 0), 0u) << g.failure;
  EXPECT_EQ(g.period, 2);  // the start itself still reaches its period-2 gait
}

}  // namespace
