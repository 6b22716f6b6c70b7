#include "core/planar_shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

namespace pdw::planar {
namespace {

// The world point a body-frame point of the shape lands on.
Eigen::Vector3d world(const ShapeSnapshot& s, const Eigen::Vector3d& body) { return s.position + s.rotation * body; }

TEST(PlanarShapes, RodEndsAreTheGivenPoints) {
  const PlanePoint a{0.3, 1.0}, b{-0.2, 0.1};
  const ShapeSnapshot s = rod(a, b, 0.05, BodyPart::shank, 1, 0.25);
  EXPECT_EQ(s.kind, ShapeKind::box);
  EXPECT_EQ(s.part, BodyPart::shank);
  EXPECT_EQ(s.leg, 1);
  const double length = std::hypot(0.5, 0.9);
  EXPECT_DOUBLE_EQ(s.size.z(), length);
  EXPECT_DOUBLE_EQ(s.size.x(), 0.05);
  EXPECT_DOUBLE_EQ(s.size.y(), 0.05);
  // The box's end faces are centred on a and b, at the lateral offset.
  EXPECT_LT((world(s, {0, 0, -0.5 * length}) - Eigen::Vector3d(0.25, a.y, a.z)).norm(), 1e-14);
  EXPECT_LT((world(s, {0, 0, 0.5 * length}) - Eigen::Vector3d(0.25, b.y, b.z)).norm(), 1e-14);
  // A proper rotation whose body x is the lateral axis.
  EXPECT_LT((s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(s.rotation.determinant(), 1.0, 1e-14);
  EXPECT_EQ(s.rotation.col(0), Eigen::Vector3d::UnitX());
}

TEST(PlanarShapes, SlabWidthLiesInThePlane) {
  const ShapeSnapshot s = slab({0, 0}, {0, -1}, 0.2, 0.1, BodyPart::thigh, 0);
  // A link hanging straight down: its in-plane width is along y, its depth along x.
  const Eigen::Vector3d across = world(s, {0, 0.5 * s.size.y(), 0}) - s.position;
  EXPECT_LT((across.cwiseAbs() - Eigen::Vector3d(0, 0.1, 0)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(s.size.x(), 0.1);
  EXPECT_DOUBLE_EQ(s.size.y(), 0.2);
}

TEST(PlanarShapes, PointMassVolumeIsProportionalToMass) {
  const double r1 = point_mass_radius(1.0, 8.0, 0.3), r8 = point_mass_radius(8.0, 8.0, 0.3);
  EXPECT_DOUBLE_EQ(r8, 0.3);          // the reference mass has the reference radius
  EXPECT_NEAR(r1, 0.15, 1e-15);       // an eighth of the mass, half the radius
  EXPECT_EQ(point_mass_radius(0.0, 8.0, 0.3), 0.0);
  const ShapeSnapshot s = point_mass({1.0, 2.0}, 1.0, 8.0, 0.3, no_leg);
  EXPECT_EQ(s.kind, ShapeKind::sphere);
  EXPECT_EQ(s.part, BodyPart::point_mass);
  EXPECT_EQ(s.leg, no_leg);
  EXPECT_EQ(s.position, Eigen::Vector3d(0.0, 1.0, 2.0));
  EXPECT_NEAR(s.size.x(), 0.15, 1e-15);
}

}  // namespace
}  // namespace pdw::planar
