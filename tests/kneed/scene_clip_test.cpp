// kneed/scene_clip: the exact model's pose as shapes.  Rod ends against the segment positions by
// hand-written trigonometry (mechanism.hpp's frames), sphere radii against the masses, the heel
// strikes counted from the walk's events.
#include "kneed/scene_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/planar_shapes.hpp"

namespace pdw::kneed {
namespace {

// Hsu Chen's kneed walker (issue 22): masses 0.5 at the hip, 0.5 on each thigh, 0.05 on each shank.
Mechanism hsu_chen() {
  Mechanism m;
  m.thigh = {0.5, 0.5, 0.3, 0.0, 0.0};
  m.shank = {0.5, 0.05, 0.15, 0.0, 0.0};
  m.hip_mass = 0.5;
  m.stance_knee_latch = true;
  m.slope = 0.05;
  m.gravity = 9.8;
  return m;
}

WalkSample pose() {
  WalkSample s;
  s.time = 1.5;
  s.hip_y = 2.0;
  s.hip_z = 0.95;
  s.thigh = {0.3, -0.2};
  s.knee = {0.0, 0.6};
  return s;
}

// A segment at angle a maps (0, −length) to length (sin a, −cos a) (mechanism.hpp).
Eigen::Vector2d down(double length, double a) { return length * Eigen::Vector2d(std::sin(a), -std::cos(a)); }

Eigen::Vector2d plane(const Eigen::Vector3d& p) { return {p.y(), p.z()}; }
Eigen::Vector2d rod_end(const ShapeSnapshot& s, double sign) {
  return plane(s.position + sign * 0.5 * s.size.z() * s.rotation.col(2));
}

const ShapeSnapshot& find(const SceneSnapshot& snap, BodyPart part, int leg, int nth = 0) {
  for (const auto& s : snap.shapes)
    if (s.part == part && s.leg == leg && nth-- == 0) return s;
  throw std::runtime_error("no such shape");
}

TEST(KneedSceneClip, RodsEndWhereTheKinematicsPutsTheKneeAndTheFoot) {
  const Mechanism m = hsu_chen();
  const WalkSample s = pose();
  const SceneSnapshot snap = scene_snapshot(m, s, 3);
  EXPECT_EQ(snap.time, 1.5);
  EXPECT_EQ(snap.steps, 3);
  EXPECT_EQ(snap.hip, Eigen::Vector3d(0.0, 2.0, 0.95));
  // Per leg: thigh, shank, foot, thigh mass, shank mass; and the hip mass.
  EXPECT_EQ(snap.shapes.size(), 11u);
  const Eigen::Vector2d hip(2.0, 0.95);
  for (int leg = 0; leg < 2; ++leg) {
    const double shank_angle = s.thigh[leg] - s.knee[leg];
    const Eigen::Vector2d knee = hip + down(0.5, s.thigh[leg]), foot = knee + down(0.5, shank_angle);
    const ShapeSnapshot& thigh = find(snap, BodyPart::thigh, leg);
    const ShapeSnapshot& shank = find(snap, BodyPart::shank, leg);
    EXPECT_EQ(thigh.kind, ShapeKind::box);
    EXPECT_LT((rod_end(thigh, -1) - hip).norm(), 1e-14) << "leg " << leg;
    EXPECT_LT((rod_end(thigh, 1) - knee).norm(), 1e-14) << "leg " << leg;
    EXPECT_LT((rod_end(shank, -1) - knee).norm(), 1e-14) << "leg " << leg;
    EXPECT_LT((rod_end(shank, 1) - foot).norm(), 1e-14) << "leg " << leg;
    EXPECT_LT((plane(find(snap, BodyPart::foot, leg).position) - foot).norm(), 1e-14);
    // The segment masses at their centres of mass: 0.3 down the thigh, 0.15 down the shank.
    EXPECT_LT((plane(find(snap, BodyPart::point_mass, leg, 0).position) - (hip + down(0.3, s.thigh[leg]))).norm(), 1e-14);
    EXPECT_LT((plane(find(snap, BodyPart::point_mass, leg, 1).position) - (knee + down(0.15, shank_angle))).norm(), 1e-14);
    // The legs are drawn on either side of the plane, leg 1 nearer the camera (+x).
    EXPECT_EQ(thigh.position.x() > 0, leg == 1);
  }
  EXPECT_LT((plane(find(snap, BodyPart::point_mass, planar::no_leg).position) - hip).norm(), 1e-14);
}

TEST(KneedSceneClip, SphereVolumesGoWithTheMasses) {
  const SceneSnapshot snap = scene_snapshot(hsu_chen(), pose(), 0);
  const double hip = find(snap, BodyPart::point_mass, planar::no_leg).size.x();
  const double thigh = find(snap, BodyPart::point_mass, 0, 0).size.x();
  const double shank = find(snap, BodyPart::point_mass, 0, 1).size.x();
  // Total mass 1.6 would be 0.15 leg lengths in radius; the hip's 0.5 is ∛(0.5/1.6) of it.
  EXPECT_NEAR(hip, planar::point_mass_radius_per_length * 1.0 * std::cbrt(0.5 / 1.6), 1e-15);
  EXPECT_DOUBLE_EQ(thigh, hip);                         // equal masses
  EXPECT_NEAR(shank / thigh, std::cbrt(0.1), 1e-15);    // a tenth of the mass
  EXPECT_LT(find(snap, BodyPart::foot, 0).size.x(), shank);  // a point foot is a dot
}

TEST(KneedSceneClip, RoundFeetAreSpheresOfTheirRadiusAndMasslessPartsAreNotDrawn) {
  Mechanism m = hsu_chen();
  m.foot.radius = 0.2;
  m.shank.mass = 0.0;
  const SceneSnapshot snap = scene_snapshot(m, pose(), 0);
  EXPECT_EQ(snap.shapes.size(), 9u);  // no shank masses
  EXPECT_EQ(find(snap, BodyPart::foot, 1).kind, ShapeKind::sphere);
  EXPECT_EQ(find(snap, BodyPart::foot, 1).size.x(), 0.2);
}

TEST(KneedSceneClip, EachSnapshotCountsTheHeelStrikesUpToItsTime) {
  WalkTrajectory w;
  for (int k = 0; k < 5; ++k) {
    WalkSample s = pose();
    s.time = 0.5 * k;
    w.samples.push_back(s);
  }
  w.events = {{EventKind::heel_strike, 0.7, 0, 0, 0, 0},
              {EventKind::knee_strike, 0.9, 1, 0, 0, 0},
              {EventKind::heel_strike, 1.0, 1, 0, 0, 0},
              {EventKind::heel_strike, 1.8, 0, 0, 0, 0}};
  const auto snaps = scene_snapshots(hsu_chen(), w);
  ASSERT_EQ(snaps.size(), 5u);
  const int expected[5] = {0, 0, 2, 2, 3};  // t = 0, 0.5, 1.0 (a strike at 1.0 counts), 1.5, 2.0
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(snaps[std::size_t(k)].steps, expected[k]) << "t = " << snaps[std::size_t(k)].time;
    EXPECT_EQ(snaps[std::size_t(k)].time, 0.5 * k);
  }
}

}  // namespace
}  // namespace pdw::kneed
