#pragma once
// Beyond the paper: a genome scored by its gait's stability instead of the distance it walks
// (walker.fitness = "stability").  A stable orbit counts only for a walker that walks onto it from
// its own start (equation 1's, from rest or pushed) in the model that certifies it, so the score
// climbs a ladder, each rung only once the one below is complete:
//   ODE steps / ode_steps                          in [0, 1]   the ODE walker (the evaluations'
//                                                              sim settings) walks from its start
//   + exact steps / walk_steps                     in [0, 1]   the exact planar model (src/kneed,
//                                                              exact Jacobians) walks from its start
//   + 1                                            the same orbit in both models: Newton finds the
//                                                  exact model's orbit of the walk's period (the
//                                                  smallest k <= max_period its last sections repeat
//                                                  with, else the closest two; period_rule: walk_period.hpp)
//                                                  from that walk's last section
//                                                  and the ODE walker's of that period from its
//                                                  walk's last section; each walk ended on its
//                                                  orbit (within settle_tolerance: it converges
//                                                  onto it, as the certificate's periodic check
//                                                  asks), the two orbits lie within orbit_tolerance
//                                                  (nearest phase) and their max |λ| within
//                                                  multiplier_tolerance (the certificate's checks,
//                                                  looser: at the GA's dt the models differ more)
//   + 2 · max(0, 1 − max|λ|)                       in [0, 2]   the orbit is stable, the more the
//                                                  better; max|λ| the larger of the two models'
//   + stable slope margin / (margin_step · margin_steps)   in [0, 1]   how far up the slope the
//                                                  exact orbit's branch stays stable (0 when unstable)
// A walker that falls in ODE scores below one whatever its exact model does; one whose two models
// walk different gaits scores two, below any orbit.  The winner is still certified (certify.hpp:
// at dt 0.001, dt/2 and fd-step x10), so walker.fitness = "stability" needs certify.required.

#include <limits>
#include <string>

#include "evolve/period_rule.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

struct StabilitySettings {
  int ode_steps = 100;           // the ODE walk from the start (as the robustness check's required steps)
  int walk_steps = 100;          // the exact model's walk from the start
  // Each walk's end to its own orbit (nearest phase): a walk that has converged onto a stable orbit
  // is there to ~1e-10 after 100 steps; one still wandering (another attractor beside a stable
  // orbit Newton finds) is 1e-3 and more away.
  double settle_tolerance = 1e-4;
  // The two models' orbits alike: looser than the certificate's 0.01 and 0.03, which judge ODE at
  // dt 0.001; the score's ODE walk is at the GA's dt (0.005), where a period-2 walker's max |λ|
  // differs from the exact model's by up to 0.03.
  double orbit_tolerance = 0.05; // |x*ODE − x*exact|_inf
  double multiplier_tolerance = 0.15;  // | max|λ|_ODE − max|λ|_exact |
  // The longest gait period looked for in the walks (a period-2 gait doubles into 4 and 8 within
  // a few thousandths of a radian: docs/sweep.md).
  int max_period = 8;
  // How the walk's period is read from its last sections (walk_period.hpp); closest_lag with
  // max_period 2 is the rule before max_period, which a run made then resumes with.
  PeriodRule period_rule = PeriodRule::smallest_repeat;
  double margin_step = 0.01;     // [rad] slope step of the branch continuation
  int margin_steps = 4;          // steps looked at up the slope (the margin is capped at their sum)
};

struct StabilityScore {
  // The ODE walk from the start.
  int ode_steps = 0;
  double ode_time = 0.0;       // its duration [time units]
  double ode_distance = 0.0;   // summed step lengths
  Outcome ode_outcome = Outcome::walking;  // walking: it completed ode_steps
  // The exact model's walk from the start (run only when the ODE walk completed).
  int steps = 0;
  int period = 0;              // of the orbit both models walk (1 .. max_period), 0 = none
  double end_distance = std::numeric_limits<double>::quiet_NaN();    // the farther walk's end from its orbit
  double orbit_distance = std::numeric_limits<double>::quiet_NaN();  // the ODE orbit to the exact one
  double ode_max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double exact_max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();  // the larger of the two, scored
  double stable_margin = 0.0;  // [rad] up the slope the branch stays stable (0 when unstable at the slope)
  double fitness = 0.0;
  std::string failure;         // the rung where the ladder stopped, and why ("" at the top)
};

// `sim`: the ODE walker's settings (dt, friction, ...); its step and time limits are not used.
StabilityScore stability_score(const Walker& walker, const SimSettings& sim, const StabilitySettings& settings = {});

}  // namespace pdw::evolve
