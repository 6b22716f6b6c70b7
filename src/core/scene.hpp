#pragma once
// Plain snapshots of a walker for drawing: shapes with poses, no physics engine types.  The
// simulation fills these; the renderer (render/video) draws them and knows nothing else.
//
// World frame (the simulation's): x = hinge axis (lateral), y = down the slope (walking direction),
// z = slope normal.  The slope is made by tilting gravity, so the ground is the plane z = 0 and a
// picture that wants the ground to look tilted rotates the view by `slope` about x.

#include <Eigen/Core>
#include <vector>

namespace pdw {

enum class ShapeKind { box, sphere };
// hub, spoke: a rimless wheel's; point_mass: a planar model's lumped mass (core/planar_shapes.hpp).
enum class BodyPart { thigh, shank, foot, point_mass, hub, spoke };

struct ShapeSnapshot {
  ShapeKind kind = ShapeKind::box;
  BodyPart part = BodyPart::thigh;
  int leg = 0;                                           // 0 = first swing (back) leg, 1 = front leg, -1 = none
  Eigen::Vector3d size = Eigen::Vector3d::Zero();        // box: full extents along body x, y, z; sphere: (r, r, r)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // centre, world frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body frame -> world frame
};

struct SceneSnapshot {
  double time = 0.0;   // simulated time
  int steps = 0;       // heel strikes counted so far
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();
  std::vector<ShapeSnapshot> shapes;
};

enum class GaitEventKind { heel_strike, knee_strike, toe_off };

struct GaitEventMark {
  GaitEventKind kind = GaitEventKind::heel_strike;
  double time = 0.0;
  int leg = 0;
};

// What a renderer needs for a whole clip: frames at a fixed frame rate, the slope to tilt the
// ground by, and the gait events to mark (the filmstrip marks heel and knee strikes).
struct SceneClip {
  double slope = 0.0;          // rad
  double fps = 30.0;
  std::vector<SceneSnapshot> frames;
  std::vector<GaitEventMark> events;
};

}  // namespace pdw
