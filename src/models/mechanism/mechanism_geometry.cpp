#include "models/mechanism/mechanism_geometry.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace pdw::models::mechanism {
namespace {

// A segment frame's vector (y, z) in the sagittal plane at angle a (kneed/mechanism.hpp).
Eigen::Vector3d turned(double a, double y, double z, double x) {
  return {x, y * std::cos(a) - z * std::sin(a), y * std::sin(a) + z * std::cos(a)};
}

ShapeSnapshot rod(BodyPart part, int leg, const Eigen::Vector3d& top, double angle, double length, double thickness) {
  ShapeSnapshot sh;
  sh.kind = ShapeKind::box;
  sh.part = part;
  sh.leg = leg;
  sh.size = {thickness, thickness, length};
  sh.position = top + turned(angle, 0.0, -0.5 * length, 0.0);
  sh.rotation = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();  // body z along the axis
  return sh;
}

}  // namespace

SceneSnapshot mechanism_scene(const kneed::Mechanism& m, const kneed::WalkSample& s, int steps) {
  SceneSnapshot scene;
  scene.time = s.time;
  scene.steps = steps;
  scene.hip = {0.0, s.hip_y, s.hip_z};
  const double leg_length = m.leg_length(), thickness = 0.04 * leg_length;
  for (int leg = 0; leg < 2; ++leg) {
    const double x = (leg == 0 ? -1.0 : 1.0) * 0.05 * leg_length;
    const double thigh = s.thigh[std::size_t(leg)], shank = thigh - s.knee[std::size_t(leg)];  // α = θ − κ
    const Eigen::Vector3d hip{x, s.hip_y, s.hip_z};
    const Eigen::Vector3d knee = hip + turned(thigh, 0.0, -m.thigh.length, 0.0);
    scene.shapes.push_back(rod(BodyPart::thigh, leg, hip, thigh, m.thigh.length, thickness));
    scene.shapes.push_back(rod(BodyPart::shank, leg, knee, shank, m.shank.length, thickness));
    ShapeSnapshot foot;
    foot.kind = ShapeKind::sphere;
    foot.part = BodyPart::foot;
    foot.leg = leg;
    const double r = m.foot.radius > 0 ? m.foot.radius : 0.03 * leg_length;
    foot.size = Eigen::Vector3d::Constant(r);
    foot.position = knee + turned(shank, m.foot.forward, -m.shank.length, 0.0);
    scene.shapes.push_back(foot);
  }
  return scene;
}

}  // namespace pdw::models::mechanism
