#include "render/video/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixture.hpp"

namespace pdw::render {
namespace {

TEST(Camera, PictureAxesAreTheTrueVerticalAndTheSlopeDirection) {
  const double slope = 0.2;
  EXPECT_NEAR(picture_up(slope).dot(picture_right(slope)), 0.0, 1e-15);
  // Gravity (0, sin s, -cos s) points straight down the picture.
  EXPECT_NEAR(picture_up(slope).dot(Eigen::Vector3d(0, std::sin(slope), -std::cos(slope))), -1.0, 1e-15);
  EXPECT_GT(picture_right(slope).y(), 0.0);
}

TEST(Camera, GroundGoesDownhillFromLeftToRight) {
  const SceneClip clip = testing::fake_clip(60, 30.0, 0.2);
  CameraSettings s;
  s.mode = CameraMode::fixed;
  const Camera cam = camera_for_frame(clip, 0, s);
  const Eigen::Vector2d uphill = project_to_pixel(cam, 640, 360, {0, -1.0, 0});
  const Eigen::Vector2d downhill = project_to_pixel(cam, 640, 360, {0, 1.0, 0});
  EXPECT_LT(uphill.x(), downhill.x());  // down the slope is to the right
  EXPECT_LT(uphill.y(), downhill.y());  // and lower in the picture (rows count from the top)
}

TEST(Camera, FixedCameraSeesTheHipMoveRight) {
  const SceneClip clip = testing::fake_clip(90, 30.0, 0.2);
  CameraSettings s;
  s.mode = CameraMode::fixed;
  double last = -1e9;
  for (std::size_t i = 0; i < clip.frames.size(); i += 10) {
    const Eigen::Vector2d p = project_to_pixel(camera_for_frame(clip, i, s), 640, 360, clip.frames[i].hip);
    EXPECT_GT(p.x(), last) << "frame " << i;
    last = p.x();
  }
}

TEST(Camera, FollowingCameraKeepsTheHipInTheMiddleColumn) {
  const SceneClip clip = testing::fake_clip(90, 30.0, 0.2);
  const CameraSettings s;  // follow by default
  for (std::size_t i : {0u, 45u, 89u}) {
    const Eigen::Vector2d p = project_to_pixel(camera_for_frame(clip, i, s), 640, 360, clip.frames[i].hip);
    // The hip bobs a little along the true vertical, but stays in the middle column.
    EXPECT_NEAR(p.x(), 320.0, 3.0) << "frame " << i;
    EXPECT_LT(p.y(), 180.0) << "the hip is above the picture's centre, frame " << i;
  }
}

TEST(Camera, AWalkerIsSizedByItsHipAndATallerFigureByItsTop) {
  // The fake walker's hip tops it: its starting hip height sizes the picture.
  SceneClip clip = testing::fake_clip(30, 30.0, 0.1);
  EXPECT_EQ(figure_height(clip), clip.frames.front().hip.z());
  // A rod standing 1 up from a hub at 0.9 (a wheel's top spoke) reaches 1.9 + its half thickness.
  ShapeSnapshot spoke;
  spoke.size = {0.04, 0.04, 1.0};
  spoke.position = {0.0, clip.frames.front().hip.y(), 1.4};
  SceneClip wheel = clip;
  wheel.frames.front().hip.z() = 0.9;
  wheel.frames.front().shapes = {spoke};
  EXPECT_NEAR(figure_height(wheel), 1.9 / 1.3, 1e-15);
  // and the whole spoke is in the picture, its top below the picture's top edge.
  const Eigen::Vector2d top = project_to_pixel(camera_for_frame(wheel, 0, {}), 640, 360, {0.0, spoke.position.y(), 1.9});
  EXPECT_GT(top.y(), 0.0);
}

TEST(Camera, RejectsAnEmptyClipAndABadIndex) {
  SceneClip empty;
  EXPECT_THROW(camera_for_frame(empty, 0, {}), std::invalid_argument);
  const SceneClip clip = testing::fake_clip(3, 30.0);
  EXPECT_THROW(camera_for_frame(clip, 3, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::render
