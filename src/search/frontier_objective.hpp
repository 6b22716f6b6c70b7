#pragma once
// What `pdw frontier` maximises (docs/frontier.md): the steepest slope at which a gene walker's
// gait is stable AND reached from its own start (section 4, equation 1: from rest, or turning at
// its push), in the exact planar model (src/kneed, exact Jacobians).
//
// gait_at_slope decides one slope: the walker, put on that slope, walks `walk_steps` strides from
// its start; Newton (exact Jacobian) finds the orbit of P^k from the walk's last section, k <= 8
// the lag its last sections repeat with most closely (reduced to the orbit's own period); the
// slope counts as *reached* when that orbit is stable (max |λ| < 1) and the walk ended within
// `settle_tolerance` of it (nearest phase); with `start_perturbation`, the walks from the start's
// θ ± that must reach a stable gait as well.
//
// frontier_value climbs a ladder of slopes (slope_min, slope_min + slope_step, ... slope_max) until
// `misses` rungs in a row are not reached after one was, then bisects between the highest reached
// rung and the rung above it `bisections` times: the steepest reached slope found is the value (a
// resolution of slope_step / 2^bisections).  A walker that
// reaches no ladder slope scores below 0 by the most strides it walked (−1 + 0.99 × fraction), so
// the optimiser sees the walkers that walk longer as better even where none is stable yet.  A
// reached walker scores its frontier slope + tie_break × (1 − max |λ| there): of two walkers with
// the same frontier the more stable one is better (tie_break 1e-4 is below the bisection's
// resolution, 0.01 / 2^4 = 6.25e-4 at the defaults).

#include <limits>
#include <string>
#include <vector>

#include "model/walker.hpp"

namespace pdw::search {

struct GaitCheckSettings {
  int walk_steps = 60;             // strides walked from the start at each slope
  int max_period = 8;              // gaits of period 1..max_period count
  double settle_tolerance = 1e-3;  // [section units] the walk's end to its orbit
  // > 0: the slope counts only when the walks from θ − this and θ + this [rad] (the same push)
  // reach a stable gait too: a start that is not knife-edge, which the ODE walker (another model
  // of the same start, docs/certify.md) is likelier to reach as well.  0: the start alone.
  double start_perturbation = 0.0;
};

struct GaitAtSlope {
  double slope = 0.0;
  bool reached = false;    // the walk from the start ends on a stable orbit
  int steps = 0;           // strides walked (walk_steps unless it fell)
  int period = 0;          // of the orbit found (0: none)
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double end_distance = std::numeric_limits<double>::quiet_NaN();       // the walk's end to its orbit
  double cost_of_transport = std::numeric_limits<double>::quiet_NaN();  // over the walk's last cycle
  std::string failure;     // why not reached ("" when reached)
};

GaitAtSlope gait_at_slope(const Walker& walker, double slope, const GaitCheckSettings& settings);

struct ObjectiveSettings {
  GaitCheckSettings gait;
  double slope_min = 0.08;   // [rad] the ladder
  double slope_max = 0.30;
  double slope_step = 0.01;
  int misses = 3;            // rungs in a row not reached that end the climb
  int bisections = 4;
};

// Throws std::invalid_argument naming the first bad field.
void validate(const ObjectiveSettings& settings);

inline constexpr double tie_break = 1e-4;

struct FrontierValue {
  double score = -1.0;       // maximised: the frontier slope (+ the tie-break) when reached, else in [−1, 0)
  bool reached = false;      // some ladder slope was reached
  GaitAtSlope top;           // the steepest slope reached, or (not reached) the longest walk
  int slopes_tried = 0;
};

FrontierValue frontier_value(const Walker& walker, const ObjectiveSettings& settings);

}  // namespace pdw::search
