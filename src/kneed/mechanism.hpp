#pragma once
// The exact planar model's mechanical parameters: two legs of a thigh and a shank (the shank
// carries the foot), hinged at the hip and the knees, on a slope made by tilting gravity.  General
// enough for the classic models (compass gait: locked knees, point feet, point masses; the simplest
// walker: hip mass >> leg mass) and for the genes' walker (kneed/from_genes.hpp maps them exactly).
//
// Frames: the sagittal plane (y down the slope, z the slope normal, ground z = 0), gravity
// |g| (sin γ, −cos γ).  A segment angle is measured about +x from the slope normal, positive when
// the segment's lower end moves forward (+y); a segment at angle a maps its frame vector (y, z) to
// (y cos a − z sin a, y sin a + z cos a).  Thigh frame: origin at the hip, axis pointing down to
// the knee.  Shank frame: origin at the knee, axis pointing down to the foot.

#include <string>

namespace pdw::kneed {

struct Segment {
  double length = 0.0;      // hip → knee (thigh), knee → foot centre along the axis (shank)
  double mass = 0.0;
  double com_along = 0.0;   // centre of mass down the axis from the segment's upper joint
  double com_across = 0.0;  // centre of mass forward of the axis (+y in the segment frame)
  double inertia = 0.0;     // about the centre of mass, about the hinge axis x
};

struct Foot {
  double radius = 0.0;      // 0 = point foot
  double forward = 0.0;     // foot centre forward of the shank axis, at the shank's lower end
};

struct Mechanism {
  Segment thigh;
  Segment shank;            // shank + foot as one rigid body
  Foot foot;
  double hip_mass = 0.0;    // point mass at the hip hinge
  bool knees_locked = false;  // knees welded straight (compass gait)
  // A stance knee latches straight at its knee strike and unlatches when its leg starts to swing
  // (the ODE walker's `stance_knee_latch` option, after McGeer's and Garcia et al.'s kneed walkers).
  bool stance_knee_latch = false;
  // With stance_knee_latch: the latch is bilateral through the heel strike too, as McGeer (1990)
  // and Hsu Chen (MIT 2007) model it.  The trailing stance knee stays locked through the heel
  // strike's impulse (which may pull on it) and unlocks only after it, as the new swing knee.
  // Without it the latch lets go just before the impulse and the knee meets it as a unilateral stop.
  bool latch_holds_heel_strike = false;
  double slope = 0.0;       // γ [rad]
  double gravity = 1.0;     // |g|

  double leg_length() const { return thigh.length + shank.length; }  // hip → foot centre along the leg
  double total_mass() const { return hip_mass + 2.0 * (thigh.mass + shank.mass); }
};

// Throws std::invalid_argument naming the first bad parameter, its value and what was expected
// (negative masses, lengths or inertias; no mass at all; a free knee whose shank has no inertia
// about the knee, which would leave the knee's acceleration undetermined; |γ| ≥ π/2; |g| ≤ 0).
void validate(const Mechanism& m);

}  // namespace pdw::kneed
