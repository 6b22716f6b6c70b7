#pragma once
// Shapes for drawing a planar (sagittal-plane) walker: a model that knows its points in the plane
// (y down the slope, z the slope normal, ground z = 0; see core/scene.hpp) turns its pose into
// ShapeSnapshots with these, so every planar model is drawn alike and the renderer knows only
// boxes and spheres.
//
//  - rod: a link between two points, a box of square section `thickness` (or `width` × `depth`).
//  - point mass: a sphere of constant density, its radius growing with the cube root of its mass:
//        r = reference_radius · ∛(m / reference_mass),
//    so volumes are in proportion to the masses and a viewer reads relative mass off the picture.
//    Planar models use reference_mass = the walker's total mass and reference_radius =
//    point_mass_radius_per_length × the leg (or spoke) length, i.e. a sphere holding the whole mass
//    would be 0.15 leg lengths in radius.
//  - ball: a sphere of a given radius (a round foot, a point foot drawn as a dot).
//
// `lateral` is the x position (across the plane); planar models keep every shape at x = 0 unless
// they want the legs drawn side by side.

#include <Eigen/Core>
#include <cmath>

#include "core/scene.hpp"

namespace pdw::planar {

struct PlanePoint {
  double y = 0.0, z = 0.0;
};

// A sphere holding the walker's whole mass is this many leg lengths in radius (see above).
inline constexpr double point_mass_radius_per_length = 0.15;
// Default rod thickness and point-foot dot, in leg lengths: thin enough that the point masses show.
inline constexpr double rod_thickness_per_length = 0.04;
inline constexpr double point_foot_radius_per_length = 0.02;
// Leg index of a shape that belongs to no leg (hip mass, wheel hub): drawn in a neutral colour.
inline constexpr int no_leg = -1;

// Radius of a constant-density sphere of `mass`: reference_radius · ∛(mass / reference_mass).
// Zero for a massless point; reference_mass must be positive.
inline double point_mass_radius(double mass, double reference_mass, double reference_radius) {
  if (!(mass > 0.0) || !(reference_mass > 0.0)) return 0.0;
  return reference_radius * std::cbrt(mass / reference_mass);
}

// A box from a to b (its body z along a → b, body x the lateral axis), `width` across the link in
// the plane and `depth` across the plane.  A zero-length link keeps the box upright.
inline ShapeSnapshot slab(PlanePoint a, PlanePoint b, double width, double depth, BodyPart part, int leg,
                          double lateral = 0.0) {
  const double dy = b.y - a.y, dz = b.z - a.z, length = std::hypot(dy, dz);
  const double uy = length > 0.0 ? dy / length : 0.0, uz = length > 0.0 ? dz / length : 1.0;
  ShapeSnapshot s;
  s.kind = ShapeKind::box;
  s.part = part;
  s.leg = leg;
  s.size = {depth, width, length};
  s.position = {lateral, 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
  s.rotation.col(0) = Eigen::Vector3d::UnitX();
  s.rotation.col(1) = Eigen::Vector3d(0.0, uz, -uy);  // body z × body x, so the frame is right-handed
  s.rotation.col(2) = Eigen::Vector3d(0.0, uy, uz);
  return s;
}

// A rod of square section `thickness` from a to b.
inline ShapeSnapshot rod(PlanePoint a, PlanePoint b, double thickness, BodyPart part, int leg, double lateral = 0.0) {
  return slab(a, b, thickness, thickness, part, leg, lateral);
}

// A sphere of `radius` centred at c.
inline ShapeSnapshot ball(PlanePoint c, double radius, BodyPart part, int leg, double lateral = 0.0) {
  ShapeSnapshot s;
  s.kind = ShapeKind::sphere;
  s.part = part;
  s.leg = leg;
  s.size = Eigen::Vector3d::Constant(radius);
  s.position = {lateral, c.y, c.z};
  return s;
}

// A point mass at c drawn as a constant-density sphere (point_mass_radius).
inline ShapeSnapshot point_mass(PlanePoint c, double mass, double reference_mass, double reference_radius, int leg,
                                double lateral = 0.0) {
  return ball(c, point_mass_radius(mass, reference_mass, reference_radius), BodyPart::point_mass, leg, lateral);
}

}  // namespace pdw::planar
