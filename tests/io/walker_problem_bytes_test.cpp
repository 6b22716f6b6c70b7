#include "io/walker_problem_bytes.hpp"

#include <gtest/gtest.h>

namespace pdw::io {
namespace {

// Every member set away from its default, so a member the encoding dropped would come back changed.
evolve::WalkerProblemSettings unusual_settings() {
  evolve::WalkerProblemSettings s;
  s.slope = 0.1234567890123;
  s.gravity = 0.51;
  s.evolve_push = true;
  s.theta_max = 0.61;
  s.stance_knee_latch = true;
  s.fixed_push = 0.07;
  s.push_max = 0.33;
  s.slope_offsets = {0.0, 0.01, -0.02};
  s.sim.dt = 0.0005;
  s.sim.max_time = 77;
  s.sim.max_steps = 12;
  s.sim.locate_impacts = false;
  s.sim.align_steps_to_impacts = false;
  s.sim.impact_steps = false;
  s.sim.persistent_contacts = false;
  s.sim.coulomb_friction = 123.5;
  s.sim.fall_fraction = 0.6;
  s.sim.hip_rise_limit = 1.7;
  s.sim.stall_time = 9;
  s.sim.min_step_fraction = 0.2;
  s.sim.box_contact_is_fall = true;
  s.sim.sample_interval = 0.03;
  s.sim.scene_interval = 0.04;
  s.sim.section_samples = true;
  s.stages = {{6.0, 0, {1, 2, 3, 4, 5}}, {12.0, 7, {0.5, 0.25, 0.125, 0.0625, 1e-300}}};
  s.stability.max_period = 2;
  s.stability.period_rule = evolve::PeriodRule::closest_lag;  // a run resumed with the rule before max_period
  return s;
}

TEST(WalkerProblemBytes, EveryMemberRoundTripsBitForBit) {
  const evolve::WalkerProblemSettings s = unusual_settings();
  const std::string bytes = walker_problem_bytes(s);
  const evolve::WalkerProblemSettings back = walker_problem_settings_from_bytes(bytes);
  EXPECT_EQ(walker_problem_bytes(back), bytes);
  EXPECT_EQ(back.slope, s.slope);
  EXPECT_EQ(back.slope_offsets, s.slope_offsets);
  EXPECT_EQ(back.sim.dt, s.sim.dt);
  EXPECT_EQ(back.sim.scene_interval, s.sim.scene_interval);
  EXPECT_TRUE(back.sim.box_contact_is_fall);
  EXPECT_TRUE(back.sim.section_samples);
  EXPECT_EQ(back.sim.coulomb_friction, 123.5);
  ASSERT_EQ(back.stages.size(), 2u);
  EXPECT_EQ(back.stages[1].max_steps, 7);
  EXPECT_EQ(back.stages[1].weights.rho, 1e-300);
  EXPECT_EQ(back.stability.max_period, 2);
  EXPECT_EQ(back.stability.period_rule, evolve::PeriodRule::closest_lag);
  // And differs from the defaults' encoding, so the comparison above can fail.
  EXPECT_NE(walker_problem_bytes(evolve::WalkerProblemSettings{}), bytes);
}

TEST(WalkerProblemBytes, TruncatedOrOverlongBytesAreAnError) {
  const std::string bytes = walker_problem_bytes(unusual_settings());
  try {
    walker_problem_settings_from_bytes(std::string_view(bytes).substr(0, bytes.size() - 3));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("walker problem settings: truncated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(walker_problem_settings_from_bytes(bytes + "x"), std::runtime_error);
  EXPECT_THROW(walker_problem_settings_from_bytes(""), std::runtime_error);
}

}  // namespace
}  // namespace pdw::io
