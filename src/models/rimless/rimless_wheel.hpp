#pragma once
// The rimless wheel (McGeer 1990; Coleman, Chatterjee & Ruina 1997): n massless spokes of length l
// from a point-mass hub, rolling down a slope γ.  Between impacts the stance spoke is an inverted
// pendulum, θ'' = (g/l) sin(θ + γ); the next spoke strikes when θ = α = π/n; the impact is
// plastic (the new spoke sticks, the old one leaves), which keeps the angular momentum about the
// new contact: ω+ = cos 2α ω−, and θ restarts at −α.
//
// θ: the stance spoke's angle from the slope normal, positive when the hub is ahead of (down the
// slope from) the foot; ω = θ'.  Section: just after an impact, where θ = −α: the one coordinate
// ω [rad/s].  Units are whatever g and l are in (pdw's file: SI, s, m, kg).
//
// Flow, guard and reset are the three functions below; rimless_stride() puts them together
// (integrate the flow, watch the guard, locate its crossing, apply the reset).  No I/O.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "analysis/stride_map.hpp"
#include "analysis/stride_map_family.hpp"
#include "core/scene.hpp"

namespace pdw::models::rimless {

struct RimlessWheel {
  int spokes = 8;              // n, >= 3
  double spoke_length = 1.0;   // l [m]
  double hub_mass = 1.0;       // m [kg]: all the mass; the motion does not depend on it, the energy does
  double gravity = 9.81;       // g [m/s²]
  double slope = 0.08;         // γ [rad]
  double absolute_tolerance = 1e-13;  // of the Runge-Kutta-Fehlberg 7(8) step control
  double relative_tolerance = 1e-13;
  double max_step = 0.01;      // [s]: no integration step may jump over an impact
  double max_stride_time = 60.0;  // [s]: a stride longer than this is a failure

  double half_angle() const;   // α = π / n: half the angle between two spokes
};

// Throws std::invalid_argument naming the first bad parameter, its value and what was expected.
void validate(const RimlessWheel& w);

// The stance phase's state, with the variation (dθ, dω) of both with respect to the section's ω.
struct State {
  double theta = 0.0, omega = 0.0;
  double dtheta = 0.0, domega = 1.0;
};

// Flow: d/dt of the state (θ' = ω, ω' = (g/l) sin(θ + γ), and the variational equations).
State flow(const RimlessWheel& w, const State& x);
// Guard (witness): crosses zero upward when the next spoke touches the ground.
double guard(const RimlessWheel& w, const State& x);
// Reset: the plastic impact of the next spoke, from the state at the guard.  The variation
// carries the saltation term (the impact time depends on ω).
State reset(const RimlessWheel& w, const State& at_impact);

// Mechanical energy [J] of the stance state with the stance foot at `foot_y` along the slope:
// ½ m l² ω² + m g (z cos γ − y sin γ) of the hub.
double energy(const RimlessWheel& w, double theta, double omega, double foot_y);
// The hub's position (y along the slope, z its normal) with the stance foot at (foot_y, 0).
Eigen::Vector2d hub_position(const RimlessWheel& w, double theta, double foot_y);

std::vector<std::string> section_coordinates();  // "omega"

// One step from a section state (ω just after an impact): the flow until the guard, the impact.
// Fails when the wheel stops and rolls back before the next spoke strikes, or times out.
// period, step_length = 2 l sin α, energy_lost at the impact, and d ω_next / d ω (jacobian).
analysis::StrideOutcome rimless_stride(const RimlessWheel& w, const Eigen::VectorXd& section);

// A step-down of `height` (vertical): from the section state, the foot of the next spoke lands on
// the ground lowered by `height` and the wheel rolls on from there.  Two steps differ from the
// gait's: the one onto the lower ground (the strike comes at theta = alpha + asin(height cos
// gamma / (2 l sin alpha)), the impact is the same, ω+ = cos 2α ω−) and the one after it (which
// starts from strike - 2 alpha instead of -alpha); after them the wheel is on its section again.
// Step lengths along the slope.  Throws std::invalid_argument for a height no spoke reaches.
double step_down_strike_angle(const RimlessWheel& w, double height);
std::vector<analysis::StrideOutcome> rimless_step_down(const RimlessWheel& w, double height, const Eigen::VectorXd& section);

analysis::StrideMap rimless_stride_map(const RimlessWheel& w);  // fills the exact Jacobian too
analysis::StrideMapFamily rimless_family(const RimlessWheel& w);

// A walk sampled every `sample_interval` (0: none), until `max_steps` impacts or `max_time`
// (0: no limit on either; not both 0) or a failing stride.
struct WheelSample {
  double time = 0.0;
  double theta = 0.0, omega = 0.0, foot_y = 0.0;
  int spoke = 0;               // the stance spoke's index, 0 .. n - 1
};
struct WheelImpact {
  double time = 0.0;
  int spoke = 0;               // the spoke that struck
  int step = 0;                // impacts so far, this one included
  double foot_y = 0.0, hub_y = 0.0;
};
struct WheelWalk {
  bool ok = true;              // false: a stride failed (`failure`)
  std::string failure;
  int steps = 0;
  double time = 0.0;
  std::vector<WheelSample> samples;
  std::vector<WheelImpact> impacts;
};
WheelWalk rimless_walk(const RimlessWheel& w, double start_omega, int max_steps, double max_time, double sample_interval);

// The wheel at a sample as shapes to draw: the hub as a sphere, each spoke as a thin box (rod).
SceneSnapshot rimless_scene(const RimlessWheel& w, const WheelSample& s, int steps);

}  // namespace pdw::models::rimless
