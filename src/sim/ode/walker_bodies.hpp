#pragma once
// The walker as ODE bodies (section 2): per leg a thigh body (box) and a shank body (box + foot
// sphere), a hinge knee with a stop at straight, a hinge hip joining the thighs at the middle of
// their upper faces, all axes +x.  Geoms collide only with the ground plane z = 0.  This class is
// the only place that knows ODE's bodies and joints; it answers the geometric questions the
// simulation loop asks and saves/restores the full dynamic state exactly.

#include <array>
#include <Eigen/Core>
#include <vector>

#include "core/scene.hpp"
#include "model/walker.hpp"
#include "sim/sim_state.hpp"
#include "sim/ode/ode_world.hpp"

namespace pdw::ode {

// Order: thigh 0, shank 0, thigh 1, shank 1.
using WalkerBodyStates = std::array<RigidBodyState, 4>;

struct ContactSettings {
  double surface_layer = 1e-4;  // penetration ODE leaves uncorrected, so resting contacts don't chatter
  double erp = 0.2;             // world ERP for a full step (scaled for partial steps)
  double cfm = 1e-10;
  double knee_stop_erp = 0.0;   // the knee stop stops velocity, it does not push back position error
  double knee_stop_cfm = 0.0;
  double coulomb_friction = 1000.0;  // > 0: Coulomb's coefficient; 0: unbounded friction (SimSettings)
};

// conj(a)·b, the rotation from a to b, inline (ODE's dQMultiply1 to rounding: a test compares).
void relative_rotation(const dReal* a, const dReal* b, dQuaternion r);

class WalkerBodies {
 public:
  WalkerBodies(World& world, const Walker& walker, const ContactSettings& contact);

  // Straight legs, leg 0 at angle `back`, leg 1 at `front`, hip at (0, 0, hip_height), at rest
  // except for a rigid rotation `push` (rad/s, forward) about leg 1's foot contact point.
  void set_initial_pose(double back, double front, double hip_height, double push);

  // Planar pose and velocities from leg angles and rates (to the slope normal, + forward): the
  // stance leg's foot touches the ground at y = contact_y and rolls without slipping; the swing
  // leg hangs from the hip.  Used to restart a stride from a Poincaré section state.
  void set_planar_state(int stance, double contact_y, const std::array<double, 8>& coords);

  WalkerBodyStates state() const;
  // Exact only for states whose quaternions are canonical (see canonicalise_quaternions).
  void set_state(const WalkerBodyStates& s);
  // ODE renormalises a quaternion it is given, which can move its last bits; replacing each body's
  // quaternion by a fixed point of that renormalisation makes state() -> set_state() exact.
  // Returns which bodies it changed: what was measured of the others still holds.
  struct Moved {
    std::array<bool, 2> thigh{}, shank{};
  };
  Moved canonicalise_quaternions();

  // How a foot meets the ground this step.  A resting foot keeps its contact joint whether or not
  // it touches (rolling lifts it by ~(h·ω)²·d per step, which would otherwise drop the contact,
  // let the foot fall a step and re-land it at a grid instant: contact chatter); the joint holds
  // the foot's depth at 0 from both sides at `depth_rate` (1/time) while the ground pushes.  A
  // foot that may land gets that contact once it touches.  Otherwise it passes freely (a foot
  // that starts a restarted stride inside the ground, from a perturbed section state, rises out).
  // `held` pins a resting foot's lowest point for the step (a two-sided contact that cannot let
  // go).  `collide` is ODE's own sphere-plane contact, made only while they touch (for comparison).
  // `frictionless` is a resting contact without its tangential rows: it can only push.
  enum class FootGround { resting, held, may_land, passes, collide, frictionless };

  // Creates this step's contact joints: the feet as `feet` says, the boxes wherever ODE finds
  // them touching.  Returns the number of box (thigh/shank) contacts, which a walker that walks
  // never makes.
  int add_ground_contacts(dJointGroupID group, const std::array<FootGround, 2>& feet, double depth_rate);

  // Penetration of leg's foot sphere into the ground (> 0 inside, < 0 clearance).
  double foot_depth(int leg) const;
  double foot_normal_velocity(int leg) const;  // of the foot's lowest point, + away from the ground
  Eigen::Vector3d foot_lowest_point(int leg) const;
  double knee_flexion(int leg) const;       // 0 at the stop, > 0 bent
  double knee_flexion_rate(int leg) const;
  // True when |knee_flexion(leg)| is certainly below `band` (> 0, small), decided from the two
  // bodies' relative rotation without the hinge angle's square root and atan2; false when it may
  // not be.  For the guards that only ask whether a straight knee has opened past a band.
  bool knee_surely_within(int leg, double band) const;
  double knee_flexion_geometric(int leg) const;  // thigh angle − shank angle (a test oracle)
  double thigh_angle(int leg) const;        // to the slope normal, + = forward
  double thigh_rate(int leg) const;
  double shank_angle(int leg) const;
  double shank_rate(int leg) const;
  Eigen::Vector3d hip() const;              // hip anchor (on thigh 0)
  Eigen::Vector3d hip_velocity() const;
  double hip_separation() const;            // distance between the hip anchors on the two thighs
  double knee_separation(int leg) const;
  bool finite() const;

  // The knee's stop row.  `bent`: ODE adds the one-sided row once the angle reaches the stop.
  // `resting`: the one-sided row is there in every step while the knee is within `rest_band` of
  // straight (a resting knee a rounding error above the stop would otherwise lose its stop for a
  // step and re-strike at a grid instant).  `held`: a two-sided row, the knee keeps its angle (the
  // stance-knee latch).  `none`: no stop at all (a knee past its stop whose strike must wait).
  enum class KneeStop { bent, resting, held, none };
  void set_knee_stop(int leg, KneeStop mode, double rest_band);
  void set_knee_locked(int leg, bool locked) { set_knee_stop(leg, locked ? KneeStop::held : KneeStop::bent, 0.0); }

  double total_mass() const { return total_mass_; }
  double leg_length() const { return leg_length_; }
  double energy() const;  // kinetic + potential in the tilted gravity field

  SceneSnapshot snapshot() const;
  dBodyID thigh_body(int leg) const { return legs_[leg].thigh; }  // for tests that add joints

 private:
  struct Leg {
    dBodyID thigh = nullptr, shank = nullptr;
    Geom thigh_box, shank_box, foot;
    dJointID knee = nullptr;
  };
  // ODE's own arrays of each body's state, in WalkerBodyStates' order: they live as long as the
  // body, so state(), called every step, reads them without four library calls a body.
  struct BodyArrays {
    const dReal *position, *quaternion, *linear_velocity, *angular_velocity;
  };
  std::array<BodyArrays, 4> arrays_{};
  const Walker walker_;
  const double coulomb_friction_;
  std::array<Leg, 2> legs_;
  Geom ground_;
  dJointID hip_ = nullptr;
  Eigen::Vector3d gravity_;
  Eigen::Vector3d shank_centre_offset_;  // shank body origin (its centre of mass) from the shank box centre
  double total_mass_ = 0.0;
  double leg_length_ = 0.0;
};

}  // namespace pdw::ode
