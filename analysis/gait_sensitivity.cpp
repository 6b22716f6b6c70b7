#include "analysis/gait_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string gsn_text(double v) { return significant_text(v, 6); }

// The nominal orbit's strides from each of its points, in phase order.
std::vector<StrideOutcome> nominal_strides(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit) {
  std::vector<StrideOutcome> out;
  for (std::size_t i = 0; i < orbit.size(); ++i) {
    StrideOutcome o = map(orbit[i]);
    if (!o.ok) throw std::invalid_argument("gait sensitivity: the orbit's stride from phase " + std::to_string(i) + " fails (" + o.failure + ")");
    out.push_back(std::move(o));
  }
  return out;
}

GaitResponse respond(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, const std::vector<StrideOutcome>& nominal,
                     const Disturbance& disturbance, double h, int phase, bool lengths, const GaitSensitivitySettings& s) {
  const int k = static_cast<int>(orbit.size());
  GaitResponse r;
  r.phase = phase;
  double sum = 0.0, largest = 0.0;
  int at = phase;  // the phase of the next step
  const auto take = [&](const StrideOutcome& step) {
    const StrideOutcome& n = nominal[static_cast<std::size_t>(at)];
    r.step_time.push_back((step.period - n.period) / h);
    sum += r.step_time.back() * r.step_time.back();
    if (lengths) {
      r.step_length.push_back((step.step_length - n.step_length) / h);
      sum += r.step_length.back() * r.step_length.back();
    }
    at = (at + 1) % k;
    const double deviation = (step.next - orbit[static_cast<std::size_t>(at)]).lpNorm<Eigen::Infinity>();
    largest = std::max(largest, deviation);
    return deviation;
  };
  const auto fall = [&](const std::string& why) {
    r.fell = true;
    r.failure = "falls " + std::to_string(r.step_time.size()) + " steps after a step-down of " + gsn_text(h) + " from phase " +
                std::to_string(phase) + " (" + why + ")";
    return r;
  };
  const std::vector<StrideOutcome> disturbed = disturbance(orbit[static_cast<std::size_t>(phase)]);
  if (disturbed.empty()) return fall("the disturbance gave no step");
  double deviation = 0.0;
  for (const StrideOutcome& step : disturbed) {
    if (!step.ok) return fall(step.failure);
    deviation = take(step);
  }
  Eigen::VectorXd x = disturbed.back().next;
  while (!(deviation <= s.decay * largest) && static_cast<int>(r.step_time.size()) < s.max_steps) {
    const StrideOutcome step = map(x);
    if (!step.ok) return fall(step.failure);
    deviation = take(step);
    x = step.next;
  }
  r.decayed = deviation <= s.decay * largest;
  r.norm = std::sqrt(sum);
  return r;
}

}  // namespace

double step_down_slope_change(double slope, double step_length, double height) {
  if (!(step_length > 0 && std::isfinite(step_length)))
    throw std::invalid_argument("step-down: the gait's step length is " + gsn_text(step_length) + ", expected > 0 (the slope step needs it)");
  const double s = height * std::cos(slope) / step_length;
  if (!(std::abs(s) < 1.0))
    throw std::invalid_argument("step-down: height " + gsn_text(height) + " is more than one step of length " + gsn_text(step_length) +
                                " can drop on slope " + gsn_text(slope));
  return std::asin(s);
}

Disturbance slope_step(const StrideMapFamily& family, double slope, double delta) {
  const StrideMap steeper = family.at(slope + delta);
  return [steeper](const Eigen::VectorXd& x) { return std::vector<StrideOutcome>{steeper(x)}; };
}

GaitSensitivity gait_sensitivity(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, const Disturbance& disturbance,
                                 double height, const GaitSensitivitySettings& s) {
  if (orbit.empty()) throw std::invalid_argument("gait sensitivity: the orbit has no points");
  if (!(height > 0 && std::isfinite(height)))
    throw std::invalid_argument("gait sensitivity: step-down height " + gsn_text(height) + ", expected > 0");
  if (s.max_steps < 1) throw std::invalid_argument("gait sensitivity: max_steps " + std::to_string(s.max_steps) + ", expected >= 1");
  if (!(s.decay > 0 && s.decay < 1)) throw std::invalid_argument("gait sensitivity: decay " + gsn_text(s.decay) + ", expected in (0, 1)");
  const std::vector<StrideOutcome> nominal = nominal_strides(map, orbit);
  GaitSensitivity g;
  g.height = height;
  g.step_length_known = std::all_of(nominal.begin(), nominal.end(), [](const StrideOutcome& o) { return std::isfinite(o.step_length); });
  g.ok = true;
  for (int p = 0; p < static_cast<int>(orbit.size()); ++p) {
    g.responses.push_back(respond(map, orbit, nominal, disturbance, height, p, g.step_length_known, s));
    const GaitResponse& r = g.responses.back();
    if (r.fell || !r.decayed) {
      if (g.ok) g.failure = r.fell ? r.failure : "the response from phase " + std::to_string(p) + " has not decayed after " +
                                                     std::to_string(s.max_steps) + " steps";
      g.ok = false;
    }
    if (!r.fell && r.norm > g.norm) g.norm = r.norm, g.phase = p;
  }
  return g;
}

}  // namespace pdw::analysis
