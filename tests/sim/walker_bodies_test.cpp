// The quaternion canonicalisation the step loop runs after every step: its normalisation is ODE's
// bit for bit, it reports exactly the bodies it changed (the step loop re-measures only those), and
// it leaves a state that state() -> set_state() reproduces exactly.
#include <gtest/gtest.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "sim/ode/canonical_quaternion.hpp"
#include "sim/ode/walker_bodies.hpp"

namespace pdw::ode {
namespace {

bool same_bits(const dReal* a, const dReal* b, int n) { return std::memcmp(a, b, n * sizeof(dReal)) == 0; }

// Each component moved by a random number of ulps: a quaternion as a step leaves it, off unit
// length in its last bits.
void move_by_ulps(dQuaternion q, std::mt19937_64& rng, std::uniform_int_distribution<int>& ulps) {
  for (int c = 0; c < 4; ++c)
    for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1) q[c] = std::nextafter(q[c], k > 0 ? 2.0 : -2.0);
}

TEST(WalkerBodies, NormalisationIsOdesBitForBit) {
  World world;  // initialises ODE
  std::mt19937_64 rng(26);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> ulps(-3, 3);
  int differed_from_input = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    dQuaternion q;
    for (auto& x : q) x = normal(rng);
    if (trial % 2 == 0) {  // near unit length, as after a step: where the last bits decide
      const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (auto& x : q) x /= l;
      move_by_ulps(q, rng, ulps);
    } else {
      for (auto& x : q) x *= std::exp2(trial % 40 - 20);
    }
    dQuaternion ours, odes;
    std::memcpy(ours, q, sizeof q);
    std::memcpy(odes, q, sizeof q);
    normalise_quaternion_as_ode(ours);
    dNormalize4(odes);
    ASSERT_TRUE(same_bits(ours, odes, 4)) << "trial " << trial;
    differed_from_input += !same_bits(odes, q, 4);
  }
  EXPECT_GT(differed_from_input, 100000);  // the comparison saw real renormalisations
}

// The factor looked up for squared lengths near 1 is the one computed, for every entry of the
// table and past both of its ends.
TEST(WalkerBodies, ReciprocalLengthIsOneOverTheSquareRootBitForBit) {
  const std::int64_t one = std::bit_cast<std::int64_t>(1.0);
  for (std::int64_t d = -200; d <= 200; ++d) {
    const double l = std::bit_cast<double>(one + d);
    const double expected = 1.0 / std::sqrt(l);
    const double got = reciprocal_length_as_ode(l);
    ASSERT_TRUE(same_bits(&got, &expected, 1)) << "l = 1 + " << d << " ulps";
  }
  for (double l : {1e-300, 0.25, 0.5, 2.0, 3.0, 1e300}) EXPECT_EQ(reciprocal_length_as_ode(l), 1.0 / std::sqrt(l)) << l;
}

// The fixed point is the one ODE's own normalisation, applied pass after pass with the same
// nudges, reaches: on quaternions as a step leaves them (within a few ulps of unit length).
TEST(WalkerBodies, FixedPointIsTheOneOdesNormalisationReaches) {
  World world;
  auto reference = [](dQuaternion q) {
    for (int attempt = 0; attempt < 16; ++attempt) {
      for (int pass = 0; pass < 4; ++pass) {
        dQuaternion n;
        std::memcpy(n, q, sizeof n);
        dNormalize4(n);
        if (std::equal(n, n + 4, q)) return;
        std::memcpy(q, n, sizeof n);
      }
      q[attempt % 4] = std::nextafter(q[attempt % 4], 2.0);
    }
  };
  std::mt19937_64 rng(2612);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> ulps(-4, 4);
  int changed = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    dQuaternion q;
    for (auto& x : q) x = normal(rng);
    dNormalize4(q);
    move_by_ulps(q, rng, ulps);
    dQuaternion expected, got;
    std::memcpy(expected, q, sizeof q);
    reference(expected);
    const bool reported = make_fixed_point_of_normalise(q, got);
    ASSERT_TRUE(same_bits(got, expected, 4)) << "trial " << trial;
    ASSERT_EQ(reported, !std::equal(q, q + 4, expected)) << "trial " << trial;
    changed += reported;
  }
  EXPECT_GT(changed, 10000);  // both outcomes seen
  EXPECT_LT(changed, 90000);
}

TEST(WalkerBodies, CanonicalisingReportsExactlyTheBodiesItChanged) {
  World world;
  const Walker walker;
  WalkerBodies bodies(world, walker, ContactSettings{});
  bodies.set_initial_pose(-0.4, 0.3, 50.0, 0.7);  // far above the ground, spinning: no contacts
  int moved_total = 0, unmoved_total = 0;
  for (int step = 0; step < 400; ++step) {
    dWorldStep(world.id(), 0.001);
    const WalkerBodyStates raw = bodies.state();
    const WalkerBodies::Moved moved = bodies.canonicalise_quaternions();
    const WalkerBodyStates canonical = bodies.state();
    for (int i = 0; i < 4; ++i) {  // thigh 0, shank 0, thigh 1, shank 1
      const bool changed = !same_bits(raw[i].quaternion, canonical[i].quaternion, 4);
      const bool reported = (i % 2 == 0 ? moved.thigh : moved.shank)[i / 2];
      ASSERT_EQ(changed, reported) << "step " << step << ", body " << i;
      ASSERT_TRUE(same_bits(raw[i].position, canonical[i].position, 3));
      (changed ? moved_total : unmoved_total) += 1;
    }
    const WalkerBodies::Moved again = bodies.canonicalise_quaternions();  // a fixed point
    for (int i = 0; i < 2; ++i) ASSERT_FALSE(again.thigh[i] || again.shank[i]) << "step " << step;
    bodies.set_state(canonical);
    const WalkerBodyStates restored = bodies.state();
    ASSERT_TRUE(std::memcmp(&restored, &canonical, sizeof canonical) == 0) << "step " << step;
  }
  EXPECT_GT(moved_total, 0);  // both branches were exercised
  EXPECT_GT(unmoved_total, 0);
}

// The step loop takes the planar state at a step's start only when the step ends near an impact,
// by going back to the start and taking the step again (WalkerSim's planar_at_start): that rests
// on a step from a restored canonical state being the same step, bit for bit, rotation matrices
// included.  A walker standing and falling onto its feet and boxes: contacts made each step.
TEST(WalkerBodies, AStepTakenAgainFromARestoredStartIsTheSameStep) {
  World world;
  const Walker walker;
  WalkerBodies bodies(world, walker, ContactSettings{});
  bodies.set_initial_pose(-0.3, 0.3, walker.genes.thigh_length + walker.genes.shank_length + walker.genes.sphere_radius, 0.5);
  using G = WalkerBodies::FootGround;
  auto step = [&] {
    bodies.add_ground_contacts(world.contacts(), {G::collide, G::collide}, 0.0);
    dWorldStep(world.id(), 0.001);
    dJointGroupEmpty(world.contacts());
  };
  auto rotations = [&] {
    std::array<double, 4 * 12> R{};
    for (int leg = 0; leg < 2; ++leg) {
      std::memcpy(&R[24 * leg], dBodyGetRotation(bodies.thigh_body(leg)), 12 * sizeof(double));
      R[24 * leg + 12] = bodies.shank_angle(leg);  // the shank's matrix, as far as the loop reads it
    }
    return R;
  };
  for (int n = 0; n < 3000; ++n) {
    step();  // once the placed start's own matrices are gone
    bodies.canonicalise_quaternions();
    const WalkerBodyStates start = bodies.state();
    step();
    const WalkerBodyStates first = bodies.state();
    const auto first_rotations = rotations();
    bodies.set_state(start);
    step();
    const WalkerBodyStates again = bodies.state();
    ASSERT_TRUE(std::memcmp(&first, &again, sizeof first) == 0) << "step " << n;
    ASSERT_TRUE(first_rotations == rotations()) << "step " << n;
  }
}

TEST(WalkerBodies, RelativeRotationIsOdesQuaternionProduct) {
  std::mt19937_64 rng(2627);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 10000; ++trial) {
    dQuaternion a, b, ours, odes;
    for (auto* q : {&a, &b}) {
      for (auto& x : *q) x = normal(rng);
      dNormalize4(*q);
    }
    relative_rotation(a, b, ours);
    dQMultiply1(odes, a, b);
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(ours[k], odes[k], 1e-15) << "trial " << trial << ", component " << k;
  }
}

// The straight-knee guard's shortcut: where it says a knee is within a band, ODE's hinge angle
// is; and it says so for every knee well inside the band (else it saves nothing).  Planar states
// and states tumbled out of the plane (where the relative rotation's cross terms count).  Flexions from
// 1e-10 to 1e-4 either way, thighs anywhere in a step's range, both legs.
TEST(WalkerBodies, KneeSurelyWithinAgreesWithOdesHingeAngle) {
  World world;
  const Walker walker;
  WalkerBodies bodies(world, walker, ContactSettings{});
  std::mt19937_64 rng(2626);
  std::uniform_real_distribution<double> angle(-1.0, 1.0), exponent(-10.0, -4.0), rate(-2.0, 2.0);
  int within = 0, outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    auto flexion = [&] { return (trial % 2 == 0 ? 1.0 : -1.0) * std::pow(10.0, exponent(rng)); };
    const std::array<double, 8> c{angle(rng), flexion(), angle(rng), flexion(), rate(rng), rate(rng), rate(rng), rate(rng)};
    const std::array<double, 8> still{c[0], c[1], c[2], c[3], 0, 0, 0, 0};
    bodies.set_planar_state(trial % 3 == 0 ? 1 : 0, angle(rng), trial % 20 != 0 ? c : still);
    if (trial % 20 == 0) {  // out of the plane: the legs tumbled about axes across the knees', knees kept
      for (int leg = 0; leg < 2; ++leg) dBodySetAngularVel(bodies.thigh_body(leg), 0.0, 10 * rate(rng), 10 * rate(rng));
      for (int k = 0; k < 20; ++k) dWorldStep(world.id(), 1e-3);
    }
    for (int leg = 0; leg < 2; ++leg) {
      const double exact = bodies.knee_flexion(leg);
      for (double band : {1e-6, 1e-7}) {
        const bool surely = bodies.knee_surely_within(leg, band);
        // It draws its line at half the band (2·|v| / |w| is the angle to ~1e-12 there): safe on
        // one side, and on the other it leaves nothing to ODE that it could have decided.
        if (surely) {
          ASSERT_LT(std::abs(exact), 0.55 * band) << "trial " << trial << ", leg " << leg;
        } else {
          ASSERT_GT(std::abs(exact), 0.45 * band) << "trial " << trial << ", leg " << leg;
        }
        (surely ? within : outside) += 1;
      }
    }
  }
  EXPECT_GT(within, 10000);
  EXPECT_GT(outside, 10000);
}

}  // namespace
}  // namespace pdw::ode
