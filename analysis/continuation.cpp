#include "analysis/continuation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pdw::analysis {
namespace {

// The longest step along `t` that respects both caps.
double step_cap(const Eigen::VectorXd& t, const ContinuationSettings& s) {
  const auto n = t.size() - 1;
  const double slope_part = std::abs(t(n));
  const double state_part = t.head(n).lpNorm<Eigen::Infinity>();
  double cap = slope_part > 0.0 ? s.max_slope_step / slope_part : INFINITY;
  if (state_part > 0.0) cap = std::min(cap, s.max_state_step / state_part);
  return cap;
}

std::string describe(const char* what, double slope) {
  std::ostringstream s;
  s << what << " " << slope;
  return s.str();
}

}  // namespace

void validate(const ContinuationSettings& s) {
  auto bad = [](const std::string& field, double value, const std::string& expected) {
    std::ostringstream m;
    m << "continuation settings: " << field << " = " << value << ", expected " << expected;
    throw std::invalid_argument(m.str());
  };
  if (!(s.slope_min <= s.slope_max)) bad("slope_max", s.slope_max, ">= slope_min");
  if (!(s.max_slope_step > 0)) bad("max_slope_step", s.max_slope_step, "> 0");
  if (!(s.max_state_step > 0)) bad("max_state_step", s.max_state_step, "> 0");
  if (!(s.min_step_ratio > 0 && s.min_step_ratio < 1)) bad("min_step_ratio", s.min_step_ratio, "in (0, 1)");
  if (s.max_points < 1) bad("max_points", s.max_points, ">= 1");
  if (s.corrector.max_iterations < 1) bad("corrector.max_iterations", s.corrector.max_iterations, ">= 1");
  if (!(s.corrector.slope_difference_step > 0))
    bad("corrector.slope_difference_step", s.corrector.slope_difference_step, "> 0");
  validate(s.corrector.analysis);
}

BranchSegment trace_branch(const StrideMapFamily& family, const OrbitPoint& start, const Eigen::VectorXd& tangent,
                           const ContinuationSettings& settings, const TraceRules& rules) {
  const auto n = start.x.size();
  const int k = start.period;
  BranchSegment seg;
  seg.points.push_back(start);
  seg.tangents.push_back(tangent.normalized());
  const double first_step = step_cap(seg.tangents.back(), settings);
  double ds = first_step;
  const double min_step = first_step * settings.min_step_ratio;
  std::string last_failure;
  while (true) {
    if (static_cast<int>(seg.points.size()) >= settings.max_points) {
      seg.end = "stopped after max_points = " + std::to_string(settings.max_points) + " points";
      return seg;
    }
    const OrbitPoint& here = seg.points.back();
    const Eigen::VectorXd& t = seg.tangents.back();
    const double heading = t(n);
    const double bound = heading > 0.0 ? settings.slope_max : settings.slope_min;
    if (heading != 0.0 && here.slope == bound) {
      seg.reached_range_end = true;
      seg.end = describe("reached the end of the slope range at", bound);
      return seg;
    }
    Eigen::VectorXd y_pred = here.y() + ds * t;
    Eigen::VectorXd constraint = t;
    bool to_bound = false;
    if ((heading > 0.0 && y_pred(n) >= bound) || (heading < 0.0 && y_pred(n) <= bound)) {
      // Land the last point on the range's end: predict to it, then correct at that slope.
      y_pred = here.y() + ((bound - here.slope) / heading) * t;
      y_pred(n) = bound;
      constraint = Eigen::VectorXd::Zero(n + 1);
      constraint(n) = 1.0;
      to_bound = true;
    }
    CorrectorResult c = correct_orbit(family, k, y_pred, constraint, settings.corrector);
    seg.strides += c.strides;
    Eigen::VectorXd next_tangent;
    if (c.ok) {
      // A corrected point far from its prediction, or further in slope than a step may go, has
      // jumped to another branch.
      const double jump = (c.point.y() - y_pred).norm();
      const double slope_move = std::abs(c.point.slope - here.slope);
      if (jump > 0.5 * ds || slope_move > 2.0 * settings.max_slope_step) {
        std::ostringstream why;
        why << "the corrector moved " << jump << " from its prediction and " << slope_move
            << " in slope (step " << ds << ")";
        c.ok = false;
        c.failure = why.str();
      } else if (std::string refused = rules.refuse ? rules.refuse(here, c.point) : std::string(); !refused.empty()) {
        c.ok = false;
        c.failure = std::move(refused);
      } else {
        next_tangent = branch_tangent(c.point, t);
        if (next_tangent.size() == 0) {
          c.ok = false;
          c.failure = describe("the branch tangent is undefined (singular bordered matrix) at slope", c.point.slope);
        }
      }
    }
    if (!c.ok) {
      last_failure = c.failure;
      ds *= 0.5;
      if (ds < min_step) {
        std::ostringstream why;
        why << "cannot be continued beyond slope " << here.slope << " (step below " << min_step
            << "): " << last_failure;
        seg.end = why.str();
        return seg;
      }
      continue;
    }
    const int iterations = c.point.iterations;
    seg.points.push_back(std::move(c.point));
    seg.tangents.push_back(next_tangent);
    if (rules.stop) {
      const std::string reason = rules.stop(seg.points.back());
      if (!reason.empty()) {
        seg.end = reason;
        return seg;
      }
    }
    if (to_bound) continue;  // the next pass sees the bound and ends the segment
    if (iterations <= 2) ds *= 1.5;
    else if (iterations >= 5) ds *= 0.6;
    ds = std::min(ds, step_cap(next_tangent, settings));
  }
}

}  // namespace pdw::analysis
