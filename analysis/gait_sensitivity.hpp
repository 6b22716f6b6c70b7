#pragma once
// The gait sensitivity norm (Hobbelen & Wisse 2007): how much a disturbance of size h changes the
// gait indicators, here step time and step length per step, over the steps until the response
// decays:  GSN = sqrt( sum_k (dT_k / h)^2 + (dL_k / h)^2 ),  dT_k, dL_k the k-th step's time and
// length minus the nominal gait's at the same phase.  A linearised measure: for small h it does
// not depend on h, so the caller measures it at two heights and compares (docs/measures.md).
//
// The disturbance is the step-down: the walker's foot lands h lower than the gait's.  A model
// whose section cannot take a lower foothold has the standard equivalent, one step on a steeper
// slope, whose foot lands h lower (slope_step below); a model that can lower a foothold gives its
// own Disturbance.  Plain functions on a stride map: no walker, no model.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "analysis/stride_map.hpp"
#include "analysis/stride_map_family.hpp"

namespace pdw::analysis {

// The steps a disturbance changes, from the section state where it starts: each with its period
// and step length; the last one's `next` is the section state after it.  An empty list or a
// failed step is a fall.
using Disturbance = std::function<std::vector<StrideOutcome>(const Eigen::VectorXd& section)>;

// The slope change delta whose one step of length `step_length` along the slope ends `height`
// lower (vertically) than on the slope gamma itself: height = step_length sin(delta) / cos(gamma).
// Throws std::invalid_argument when there is no such delta (|height cos gamma| > step_length,
// or a step length that is not > 0).
double step_down_slope_change(double slope, double step_length, double height);

// One step on slope + delta (the family's map there), then the gait's slope again.
Disturbance slope_step(const StrideMapFamily& family, double slope, double delta);

struct GaitSensitivitySettings {
  int max_steps = 2000;  // steps followed after the disturbance
  double decay = 1e-6;   // the response has decayed when |x_k - orbit|_inf <= decay * its largest
};

// The response to a disturbance at one phase of the orbit.
struct GaitResponse {
  int phase = 0;                          // the orbit point the disturbance starts from
  std::vector<double> step_time;          // dT_k / h, k = 0 .. steps - 1 (the disturbed steps first)
  std::vector<double> step_length;        // dL_k / h; empty when the map does not know step lengths
  double norm = 0.0;                      // the GSN from this phase
  bool decayed = false;                   // false: max_steps passed first
  bool fell = false;
  std::string failure;                    // when it fell
};

struct GaitSensitivity {
  double height = 0.0;
  bool ok = false;                        // every phase's response decayed without a fall
  double norm = 0.0;                      // the largest over the phases
  int phase = 0;                          // where it is largest
  bool step_length_known = false;         // false: step time only
  std::vector<GaitResponse> responses;    // one per orbit point
  std::string failure;                    // why not ok, in words
};

// `orbit`: the k section states of a period-k orbit of `map` (orbit_points()).  Throws
// std::invalid_argument for an empty orbit, a height that is not > 0 and finite, or bad settings;
// a stride of the nominal orbit that fails is std::invalid_argument too (it is no orbit).
GaitSensitivity gait_sensitivity(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit,
                                 const Disturbance& disturbance, double height, const GaitSensitivitySettings& settings = {});

}  // namespace pdw::analysis
