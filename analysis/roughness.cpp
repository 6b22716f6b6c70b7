#include "analysis/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

bool is_flat(const std::vector<double>& q, int first, int last, double& value) {
  std::vector<double> run(q.begin() + first, q.begin() + last + 1);
  for (double v : run)
    if (!std::isfinite(v)) return false;
  value = median(run);
  for (double v : run)
    if (std::abs(v - value) > plateau_width * std::abs(value)) return false;
  return value > 0.0;
}

}  // namespace

std::vector<double> log_spaced_steps(double smallest, double largest, int per_decade) {
  if (!(smallest > 0 && largest >= smallest && per_decade >= 1))
    throw std::invalid_argument("roughness steps: need 0 < smallest <= largest and per_decade >= 1");
  const double decades = std::log10(largest / smallest);
  const int n = static_cast<int>(std::lround(decades * per_decade));
  std::vector<double> steps;
  for (int i = 0; i <= n; ++i) steps.push_back(n == 0 ? smallest : smallest * std::pow(largest / smallest, double(i) / n));
  return steps;
}

Plateau find_plateau(const std::vector<double>& q) {
  Plateau best;
  const int n = static_cast<int>(q.size());
  for (int first = 0; first + 1 < n; ++first) {
    double value = 0.0;
    for (int last = first + 1; last < n && is_flat(q, first, last, value); ++last) {
      if (!best.found() || last - first > best.last - best.first) best = {first, last, value};
    }
  }
  return best;
}

RoughnessProbe probe_roughness(const StrideMap& map, const Eigen::VectorXd& x, int k,
                               const std::vector<double>& steps) {
  if (steps.empty()) throw std::invalid_argument("roughness probe: no steps");
  for (double h : steps)
    if (!(h > 0)) throw std::invalid_argument("roughness probe: step " + message_text(h) + ", expected > 0");
  RoughnessProbe r;
  r.at = x;
  r.k = k;
  r.steps = steps;
  std::sort(r.steps.begin(), r.steps.end());
  const auto n = x.size();
  const StrideOutcome base = iterate_stride(map, x, k);
  if (!base.ok) {
    r.failure = "the unperturbed stride failed: " + base.failure;
    return r;
  }
  r.quotient.setConstant(static_cast<Eigen::Index>(r.steps.size()), n, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t s = 0; s < r.steps.size(); ++s) {
      Eigen::VectorXd moved = x;
      moved(i) += r.steps[s];
      const StrideOutcome o = iterate_stride(map, moved, k);
      if (!o.ok) {
        std::ostringstream why;
        why << "h = " << r.steps[s] << ", direction " << i << ": " << o.failure;
        r.failures.push_back(why.str());
        continue;
      }
      r.quotient(static_cast<Eigen::Index>(s), i) = (o.next - base.next).lpNorm<Eigen::Infinity>() / r.steps[s];
    }
    const Eigen::VectorXd column = r.quotient.col(i);
    r.plateaus.push_back(find_plateau(std::vector<double>(column.data(), column.data() + column.size())));
  }
  return r;
}

}  // namespace pdw::analysis
