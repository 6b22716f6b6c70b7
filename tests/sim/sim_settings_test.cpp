// Settings no simulation can run with are refused before it starts, naming the setting: a NaN
// max_time used to mean "no limit" (`pdw simulate --seconds nan` never ended), a NaN dt gave an
// `ode_error` outcome with exit 0, a NaN sample_interval a sample every step.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "shared/walkers.hpp"
#include "sim/simulate.hpp"
#include "sim/walker_sim.hpp"

namespace pdw {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

std::string refusal(const std::function<void(SimSettings&)>& change) {
  SimSettings s;
  change(s);
  try {
    simulate(pdw_test::slope005_walker(), s);
  } catch (const std::invalid_argument& e) {
    EXPECT_THROW(WalkerSim(pdw_test::slope005_walker(), s), std::invalid_argument);
    return e.what();
  }
  return "accepted";
}

TEST(SimSettings, NonFiniteOrNegativeValuesAreRefusedByName) {
  EXPECT_EQ(refusal([](SimSettings& s) { s.dt = nan; }), "simulation settings: dt = nan, expected a finite number > 0");
  EXPECT_EQ(refusal([](SimSettings& s) { s.dt = 0; }), "simulation settings: dt = 0, expected a finite number > 0");
  EXPECT_EQ(refusal([](SimSettings& s) { s.max_time = nan; }),
            "simulation settings: max_time = nan, expected a finite number >= 0 (0 = no limit)");
  EXPECT_EQ(refusal([](SimSettings& s) { s.max_time = inf; }),
            "simulation settings: max_time = inf, expected a finite number >= 0 (0 = no limit)");
  EXPECT_EQ(refusal([](SimSettings& s) { s.sample_interval = nan; }),
            "simulation settings: sample_interval = nan, expected a finite number >= 0 (0 = none)");
  EXPECT_EQ(refusal([](SimSettings& s) { s.scene_interval = -1; }),
            "simulation settings: scene_interval = -1, expected a finite number >= 0 (0 = none)");
  EXPECT_EQ(refusal([](SimSettings& s) { s.max_steps = -1; }),
            "simulation settings: max_steps = -1, expected a whole number >= 0 (0 = no limit)");
  EXPECT_EQ(refusal([](SimSettings& s) { s.stall_time = nan; }), "simulation settings: stall_time = nan, expected a finite number >= 0");
  EXPECT_EQ(refusal([](SimSettings& s) { s.fall_fraction = nan; }), "simulation settings: fall_fraction = nan, expected a finite number");
}

// Rows a reader takes to be sample_interval apart (issue 26, probe 7): 1e-6 at dt 0.001 gave
// rows 0.001 apart while the summary recorded 1e-06, 0.0015 gaps of 0.001 and 0.002.
TEST(SimSettings, ASampleIntervalThatIsNoWholeNumberOfStepsIsRefused) {
  EXPECT_EQ(refusal([](SimSettings& s) { s.sample_interval = 1e-6; }),
            "simulation settings: sample_interval = 1e-06, expected 0 (none) or a whole number of time steps dt = 0.001 "
            "(rows are taken on integration steps), e.g. 0.001");
  EXPECT_EQ(refusal([](SimSettings& s) { s.sample_interval = 0.0015; }),
            "simulation settings: sample_interval = 0.0015, expected 0 (none) or a whole number of time steps dt = 0.001 "
            "(rows are taken on integration steps), e.g. 0.002");
  SimSettings s;
  for (double interval : {0.001, 0.002, 0.01, 0.02, 0.3}) {
    s.sample_interval = interval;
    EXPECT_NO_THROW(validate(s)) << interval;
  }
  s.dt = 0.0003;
  s.sample_interval = 0.0099;  // 33 steps, as rounding leaves it
  EXPECT_NO_THROW(validate(s));
}

TEST(SimSettings, HugeValuesPrintShortly) {
  EXPECT_EQ(refusal([](SimSettings& s) { s.dt = -1e308; }), "simulation settings: dt = -1e+308, expected a finite number > 0");
}

TEST(SimSettings, TheDefaultsAndTheGaSettingsAreAccepted) {
  SimSettings s;
  EXPECT_NO_THROW(validate(s));
  s.max_time = 0;
  s.max_steps = 3;
  s.sample_interval = 0.01;
  EXPECT_NO_THROW(validate(s));
}

}  // namespace
}  // namespace pdw
