#pragma once
// Pseudo-arclength continuation of a branch of period-k orbits in the slope: from a corrected
// point and a tangent, predict along the tangent, correct with orbit_corrector.hpp, take the new
// tangent, repeat.  The step adapts: it grows after quick corrections, halves after a failed one,
// and is capped so that no step moves the slope by more than max_slope_step or the orbit by more
// than max_state_step.  A branch ends, with the reason in words, where it leaves the slope range
// (its last point is then put on the range's end), where the corrector fails even at a tiny step
// (the orbit stops existing, or the walker falls on it), or after max_points points, so it never
// runs forever.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "analysis/orbit_corrector.hpp"

namespace pdw::analysis {

struct ContinuationSettings {
  double slope_min = 0.0;             // [rad] the branch ends where it leaves [slope_min, slope_max]
  double slope_max = 0.0;
  double max_slope_step = 1e-4;       // [rad] per step
  double max_state_step = 0.01;       // [section units] |dx|_inf per step
  double min_step_ratio = 1e-4;       // a step shorter than this x the first ends the branch
  int max_points = 5000;              // per traced segment
  CorrectorSettings corrector;
};

// Throws std::invalid_argument naming the first bad field.
void validate(const ContinuationSettings& settings);

struct BranchSegment {
  std::vector<OrbitPoint> points;        // the start first
  std::vector<Eigen::VectorXd> tangents; // one per point, unit, along the direction of travel
  bool reached_range_end = false;        // the last point lies on slope_min or slope_max
  std::string end;                       // why the segment ends, in words
  int strides = 0;                       // single steps simulated
};

// A rule on a corrected point that returns a reason, or an empty string to go on.
using StopRule = std::function<std::string(const OrbitPoint&)>;
// A rule on a corrected point given the point before it: a reason to refuse the step (it is then
// retaken at half the length, like a failed correction), or an empty string to take it.
using StepRule = std::function<std::string(const OrbitPoint& from, const OrbitPoint& to)>;

struct TraceRules {
  StopRule stop;             // ends the segment after a point (a doubled orbit that merged back)
  StepRule refuse;           // refuses a step that left the branch (a doubled orbit that fell onto its parent)
};

BranchSegment trace_branch(const StrideMapFamily& family, const OrbitPoint& start, const Eigen::VectorXd& tangent,
                           const ContinuationSettings& settings, const TraceRules& rules = {});

}  // namespace pdw::analysis
