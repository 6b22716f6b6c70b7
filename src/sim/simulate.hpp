#pragma once
// One simulation of a walker from its initial condition (section 4) to an outcome.  Plain values in,
// plain values out; no I/O.  Safe to call from many threads at once (each call owns its ODE world),
// and deterministic: the same Walker and SimSettings give a bit-identical SimResult.

#include <string>
#include <vector>

#include "core/scene.hpp"
#include "model/walker.hpp"
#include "sim/outcome.hpp"

namespace pdw {

struct SimSettings {
  double dt = 0.001;             // integration step (time units of the paper)
  double max_time = 60.0;        // stop after this much simulated time (0 = no limit)
  int max_steps = 0;             // stop after this many heel strikes (0 = no limit)
  bool locate_impacts = true;    // bisect a step so each new impact starts at ~zero penetration
  bool align_steps_to_impacts = true;  // after a located impact, full steps start at the impact
  // A located impact gets its own step of 1e-6·dt with ERP 0 and CFM scaled to the step, which
  // solves the plastic impulse problem at the impact instant; the heel-strike section is taken
  // right after it (instead of after a full step that mixes the impulse with dt of motion).
  bool impact_steps = true;
  // A resting foot keeps its ground contact and a resting knee its stop in every step, instead of
  // ODE re-deciding from the sign of a rounding-sized gap each step (contact chatter).  This and
  // impact_steps take effect only with locate_impacts.
  bool persistent_contacts = true;
  // Friction of the ground on the feet.  > 0: Coulomb friction with this coefficient,
  // |tangential| <= mu * normal (ODE's friction pyramid, dContactApprox1): an unloaded foot is free.
  // 1000 is high enough that no loaded foot slips, and with it the walker converges to the exact
  // model at first order in dt (docs/model.md, "Why Coulomb friction").  0: unbounded (ODE's
  // mu = dInfinity), so a contact can hold a foot sideways while pressing on it with no force at
  // all (at heel strike it holds the trailing foot that the impulse would lift).
  double coulomb_friction = 1000.0;
  double fall_fraction = 0.7;    // fell when the hip drops below this fraction of its start height
  double hip_rise_limit = 1.5;   // blew up when the hip rises above this multiple of its start height
  double stall_time = 15.0;      // stalled when no heel strike happens for this long
  double min_step_fraction = 0.1;  // a heel strike counts when the foot lands this many leg lengths ahead
  bool box_contact_is_fall = false;  // a thigh or shank box touching the ground counts as a fall
  // Recording (all off for the GA): samples every `sample_interval` (0 = none), scene snapshots
  // every `scene_interval` (0 = none), both on exact multiples of the interval.
  double sample_interval = 0.0;
  double scene_interval = 0.0;
  // Also a sample at each Poincare section (just after a heel strike's impact, where the stride
  // map takes it), between the interval's, with Sample::heel_strikes counting them: a trajectory
  // another tool can cut into the model's own sections (pdw simulate --section-rows).
  bool section_samples = false;
};

struct GaitEvent {
  GaitEventKind kind = GaitEventKind::heel_strike;
  double time = 0.0;
  int leg = 0;       // the leg whose foot lands / knee strikes / foot leaves
  int step = 0;      // heel strikes so far, this one included
  double foot_x = 0, foot_y = 0, foot_z = 0;  // contact point (heel strike, toe-off) or the hip (knee strike)
  double hip_y = 0;
};

struct Sample {
  double time = 0.0;
  double hip[3] = {0, 0, 0};
  double hip_velocity[3] = {0, 0, 0};
  double hip_angle = 0.0, hip_rate = 0.0;  // leg 1 thigh relative to leg 0 thigh
  double knee[2] = {0, 0}, knee_rate[2] = {0, 0};   // flexion, >= 0 at the stop
  double thigh_angle[2] = {0, 0};  // to the slope normal, positive = forward (down the slope)
  double thigh_rate[2] = {0, 0};
  bool foot_contact[2] = {false, false};
  double energy = 0.0;             // kinetic + potential (tilted gravity), total mechanical
  int stance_leg = 0;
  // With SimSettings::section_samples: the Poincare sections so far, this sample's own included;
  // it grows at the sample taken just after a heel strike's impact (the model's section).
  int heel_strikes = 0;
};

struct SimResult {
  Outcome outcome = Outcome::walking;
  std::string reason;            // human-readable, e.g. "hip fell below 0.7 of its start height at t=7.71"
  int steps = 0;                 // heel strikes counted
  double sim_time = 0.0;
  double hip_start[3] = {0, 0, 0};
  double hip_end[3] = {0, 0, 0};
  double distance = 0.0;         // hip displacement down the slope (y), = ΔY of equation 2
  double lateral = 0.0;          // |ΔX| of the hip
  double hip_dz_max = 0.0;       // max |z − z0| of the hip during the run, = |ΔZ|max
  double hip_dz_mean = 0.0;      // time average of |z − z0|, = <ΔZ>
  std::vector<GaitEvent> events;
  std::vector<Sample> samples;
  std::vector<SceneSnapshot> scenes;
};

// Throws std::invalid_argument naming the first setting that no simulation can run with: a dt
// that is not a finite number > 0, a negative or non-finite time, interval or limit.  (A NaN
// max_time used to mean "no limit", a NaN sample_interval "every step".)  WalkerSim checks it.
void validate(const SimSettings& settings);

SimResult simulate(const Walker& walker, const SimSettings& settings);

}  // namespace pdw
