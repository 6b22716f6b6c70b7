#include "render/video/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdw::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double deg) { return deg * kPi / 180.0; }

// The highest point of a shape above the ground (z).
double shape_top(const ShapeSnapshot& s) {
  if (s.kind == ShapeKind::sphere) return s.position.z() + s.size.x();
  double reach = 0.0;
  for (int j = 0; j < 3; ++j) reach += 0.5 * std::abs(s.rotation(2, j)) * s.size(j);
  return s.position.z() + reach;
}

}  // namespace

Eigen::Vector3d picture_up(double slope) { return {0.0, -std::sin(slope), std::cos(slope)}; }
Eigen::Vector3d picture_right(double slope) { return {0.0, std::cos(slope), std::sin(slope)}; }

double figure_height(const SceneClip& clip) {
  if (clip.frames.empty()) throw std::invalid_argument("figure_height: the clip has no frames");
  const SceneSnapshot& first = clip.frames.front();
  // Above the visible part of the picture a figure would be cut: 1.3 hip heights leaves a margin
  // under the top of the default view (look-at at half the height, 35° field at 3.2 heights).
  constexpr double reach = 1.3;
  double top = 0.0;
  for (const auto& shape : first.shapes) top = std::max(top, shape_top(shape));
  const double hip = first.hip.z() > 1e-6 ? first.hip.z() : 1.0;
  return top > reach * hip ? top / reach : hip;
}

Camera camera_for_frame(const SceneClip& clip, std::size_t index, const CameraSettings& s) {
  if (clip.frames.empty()) throw std::invalid_argument("camera_for_frame: the clip has no frames");
  if (index >= clip.frames.size())
    throw std::invalid_argument("camera_for_frame: frame " + std::to_string(index) + " of a clip of " +
                                std::to_string(clip.frames.size()));
  const Eigen::Vector3d hip0 = clip.frames.front().hip;
  const double height = figure_height(clip);
  double y = clip.frames[index].hip.y();
  if (s.mode == CameraMode::fixed)
    y = std::isnan(s.fixed_y) ? 0.5 * (hip0.y() + clip.frames.back().hip.y()) : s.fixed_y;

  Camera c;
  c.scale = height;
  c.up = picture_up(clip.slope);
  c.fov_y = radians(s.fov_y_deg);
  // Look at a point straight below the hip's line in the picture (along the true vertical), so
  // the walker sits in the middle and the tilted ground line stays put in a following camera.
  const Eigen::Vector3d hip_line(hip0.x(), y, height);
  c.target = hip_line - c.up * ((1.0 - s.target_height) * height);
  const double distance = s.distance > 0 ? s.distance : 3.2 * height;
  const double el = radians(s.elevation_deg), az = radians(s.azimuth_deg);
  const Eigen::Vector3d side = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d dir = std::cos(el) * (std::cos(az) * side + std::sin(az) * picture_right(clip.slope)) +
                              std::sin(el) * c.up;
  c.eye = c.target + distance * dir;
  c.near_plane = 0.02 * distance;
  c.far_plane = 60.0 * distance;
  return c;
}

Eigen::Matrix4d view_matrix(const Camera& c) {
  const Eigen::Vector3d f = (c.target - c.eye).normalized();
  const Eigen::Vector3d r = f.cross(c.up).normalized();
  const Eigen::Vector3d u = r.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& c, double aspect) {
  const double t = 1.0 / std::tan(0.5 * c.fov_y);
  const double n = c.near_plane, f = c.far_plane;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Vector2d project_to_pixel(const Camera& c, int width, int height, const Eigen::Vector3d& point) {
  const Eigen::Vector4d clip = projection_matrix(c, double(width) / height) * view_matrix(c) *
                               Eigen::Vector4d(point.x(), point.y(), point.z(), 1.0);
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return {(nx * 0.5 + 0.5) * width, (0.5 - ny * 0.5) * height};
}

}  // namespace pdw::render
