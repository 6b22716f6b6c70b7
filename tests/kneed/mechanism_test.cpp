// The genes map onto the exact model's mechanism as the ODE walker builds its bodies.
#include <gtest/gtest.h>

#include "kneed/dynamics.hpp"
#include "kneed/from_genes.hpp"
#include "model/initial_pose.hpp"
#include "model/leg_pose.hpp"
#include "shared/walkers.hpp"
#include "sim/ode/walker_mass.hpp"

namespace pdw::kneed {
namespace {

void expect_same_bodies(const Genes& g) {
  const Mechanism m = mechanism_from_genes(g, 0.1, 0.5099);
  const ode::MassProperties thigh = ode::thigh_mass(g), shank = ode::shank_mass(g);
  EXPECT_NEAR(m.thigh.mass, thigh.mass, 1e-12);
  EXPECT_NEAR(m.thigh.inertia, thigh.inertia(0, 0), 1e-12);
  EXPECT_NEAR(m.thigh.com_along, 0.5 * g.thigh_length, 1e-15);  // ODE: the box's own centre
  EXPECT_NEAR(m.shank.mass, shank.mass, 1e-12);
  EXPECT_NEAR(m.shank.inertia, shank.inertia(0, 0), 1e-12);
  // ODE's centre is relative to the shank box centre (y forward, z up); ours is from the knee.
  EXPECT_NEAR(m.shank.com_across, shank.centre.y(), 1e-12);
  EXPECT_NEAR(m.shank.com_along, 0.5 * g.shank_length - shank.centre.z(), 1e-12);
  EXPECT_NEAR(shank.centre.x(), 0.0, 1e-15);  // planar: nothing off the sagittal plane
  EXPECT_NEAR(m.foot.radius, g.sphere_radius, 0.0);
  EXPECT_NEAR(m.foot.forward, g.sphere_radius, 0.0);  // the forward offset of docs/model.md
  EXPECT_NEAR(m.leg_length(), pdw::leg_length(g), 1e-15);
}

TEST(KneedMechanism, GenesGiveTheOdeWalkersMassesAndInertias) {
  expect_same_bodies(Genes{});
  expect_same_bodies(pdw_test::slope005_walker().genes);
}

TEST(KneedMechanism, InitialStateIsEquationOneWithBothFeetOnTheGround) {
  const pdw::Walker w = pdw_test::slope005_walker();
  const Model model(mechanism_from_walker(w));
  const HybridState<double> x = initial_state(w);
  const double y_ref = x.contact_y + model.mechanism.foot.radius * (x.q[0] - x.q[1]);
  const Vec2 hip = support_point(model, {x.q, x.rate}, y_ref, Point::hip);
  EXPECT_NEAR(hip.y, 0.0, 1e-12);
  EXPECT_NEAR(hip.z, initial_pose(w.genes).hip_height, 1e-12);
  const Support<double> s = support_dynamics(model, SupportState<double>{x.q, x.rate}, {true, true});
  EXPECT_NEAR(s.swing_gap, 0.0, 1e-12);
  EXPECT_EQ(x.stance_leg, 1);  // the front leg stands
  EXPECT_EQ(x.swing_foot, SwingFoot::rolling);
  // The push is a rigid rotation about the front foot's contact point: every segment turns alike.
  for (int i : {0, 2}) EXPECT_DOUBLE_EQ(x.rate[i], -w.options.initial_push);
}

TEST(KneedMechanism, ValidateNamesTheBadParameter) {
  Mechanism m = mechanism_from_genes(Genes{}, 0.1, 0.5);
  Mechanism bad = m;
  bad.thigh.mass = -1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = m;
  bad.shank = {0.5, 0.0, 0.0, 0.0, 0.0};  // a free knee with nothing to swing
  try {
    validate(bad);
    FAIL() << "a massless shank on a free knee was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shank inertia about the knee"), std::string::npos) << e.what();
  }
  bad.knees_locked = true;  // fine once the knee is locked
  EXPECT_NO_THROW(validate(bad));
  bad = m;
  bad.gravity = 0.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = m;
  bad.latch_holds_heel_strike = true;  // a latch that holds through the heel strike, but no latch
  try {
    validate(bad);
    FAIL() << "latch_holds_heel_strike without stance_knee_latch was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("latch_holds_heel_strike"), std::string::npos) << e.what();
  }
  bad.stance_knee_latch = true;
  EXPECT_NO_THROW(validate(bad));
}

}  // namespace
}  // namespace pdw::kneed
