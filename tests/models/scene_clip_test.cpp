// Model::scene_clip: every model that draws gives one frame per 1/fps with its bodies on the
// ground where they should be, and refuses a trajectory simulated without frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "models/registry.hpp"
#include "shared/walker_folder.hpp"

namespace {

using namespace pdw::models;

// Whether a rod (a spoke, a shank) ends on the ground at y: the stance foot.  (The compass gait's
// swing foot passes through the ground at mid-stance, the scuff its file ignores, and both feet
// are down at a heel strike, so "the lowest end" would not do.)
bool a_rod_ends_on_the_ground_at(const pdw::SceneSnapshot& s, double y) {
  for (const auto& sh : s.shapes) {
    if (sh.kind != pdw::ShapeKind::box) continue;
    Eigen::Vector3d axis = sh.rotation.col(2);
    if (axis.z() > 0) axis = -axis;
    const Eigen::Vector3d end = sh.position + 0.5 * sh.size.z() * axis;
    if (std::abs(end.z()) < 1e-9 && std::abs(end.y() - y) < 1e-9) return true;
  }
  return false;
}

// Where the stance foot is at time t: where the last heel strike put it (0 before the first).
double stance_foot_y(const Trajectory& t, double time) {
  double y = 0.0;
  for (const auto& e : t.events)
    if (e.kind == pdw::GaitEventKind::heel_strike && e.time <= time) y = e.foot_y;
  return y;
}

TEST(SceneClip, TheRimlessWheelAndTheCompassGaitStandOnTheGroundInEveryFrame) {
  for (const char* file : {"rimless-wheel.json", "compass-gait.json"}) {
    const auto m = open_walker_file(pdw_test::shipped_walkers_dir + file);
    const Trajectory t = m->simulate({.max_time = 2.0, .frame_interval = 1.0 / 30});
    const pdw::SceneClip clip = m->scene_clip(t, 30);
    ASSERT_EQ(clip.frames.size(), 61u) << file;
    EXPECT_EQ(clip.slope, m->slope());
    EXPECT_NEAR(clip.frames[30].time, 1.0, 1e-12);
    EXPECT_GE(clip.frames.back().steps, 2) << file;
    EXPECT_FALSE(clip.events.empty());
    for (const auto& f : clip.frames) {
      EXPECT_TRUE(a_rod_ends_on_the_ground_at(f, stance_foot_y(t, f.time))) << file << " at t = " << f.time;
      EXPECT_GT(f.hip.z(), 0.5) << file;
    }
  }
}

TEST(SceneClip, TheOdeWalkerDrawsItsOwnBodies) {
  const auto m = open_walker_file(pdw_test::shipped_walkers_dir + "slope0.05-push.json");
  const pdw::SceneClip clip = m->scene_clip(m->simulate({.max_time = 1.0, .frame_interval = 0.1}), 10);
  ASSERT_EQ(clip.frames.size(), 11u);
  EXPECT_EQ(clip.frames[0].shapes.size(), 6u);  // per leg: thigh box, shank box, foot sphere
  EXPECT_NEAR(clip.frames[10].time, 1.0, 1e-12);
}

TEST(SceneClip, ATrajectoryWithoutFramesIsRefused) {
  const auto m = open_walker_file(pdw_test::shipped_walkers_dir + "rimless-wheel.json");
  EXPECT_THROW(m->scene_clip(m->simulate({.max_steps = 2}), 30), std::invalid_argument);
  EXPECT_THROW(m->scene_clip(m->simulate({.max_steps = 2, .frame_interval = 0.1}), 30), std::invalid_argument);
}

}  // namespace
