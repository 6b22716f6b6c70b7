#pragma once
// Where the camera stands for each frame of a clip, and the matrices that follow from it.
// Pure geometry (no GL), so tests can project a body centre to the pixel it should land on.
//
// The picture's vertical is the true vertical, -gravity = (0, -sin slope, cos slope) in the world
// frame, so the ground plane z = 0 shows tilted and the walker goes downhill from left to right:
// the camera stands on the +x side of the hinge axis and looks along -x.

#include <Eigen/Core>
#include <cstddef>

#include "core/scene.hpp"
#include "render/video/render_settings.hpp"

namespace pdw::render {

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y = 0.6;        // rad
  double near_plane = 0.05;
  double far_plane = 500.0;
  double scale = 1.0;        // figure_height: sizes the ground, shadow lift and fog
};

// The true vertical in the world frame for a slope (rad).
Eigen::Vector3d picture_up(double slope);
// The picture's horizontal pointing right (down the slope).
Eigen::Vector3d picture_right(double slope);

// The height that sizes a clip's picture (camera distance, look-at point, ground stripes): the
// starting hip height, so small and large walkers fill the picture alike; or, for a figure that
// reaches above 1.3 times its hip (a rimless wheel's spokes over its hub), its first frame's top
// over 1.3, so the whole figure stays in the picture.  1 when the hip starts on the ground.
double figure_height(const SceneClip& clip);

// The camera for frame `index` of `clip` (throws std::invalid_argument on an empty clip or a bad index).
Camera camera_for_frame(const SceneClip& clip, std::size_t index, const CameraSettings& settings);

Eigen::Matrix4d view_matrix(const Camera& camera);
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);

// Pixel (column, row from the top; pixel centres at +0.5) where a world point lands.
Eigen::Vector2d project_to_pixel(const Camera& camera, int width, int height, const Eigen::Vector3d& point);

}  // namespace pdw::render
