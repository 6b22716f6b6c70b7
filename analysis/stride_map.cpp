#include "analysis/stride_map.hpp"

#include <algorithm>
#include <cassert>

namespace pdw::analysis {

StrideOutcome iterate_stride(const StrideMap& map, const Eigen::VectorXd& section, int k) {
  assert(k >= 1);
  StrideOutcome total;
  total.ok = true;
  total.next = section;
  total.step_length = 0.0;
  total.energy_lost = 0.0;
  for (int i = 0; i < k; ++i) {
    StrideOutcome one = map(total.next);
    if (!one.ok) {
      one.failure = "step " + std::to_string(i + 1) + " of " + std::to_string(k) + ": " + one.failure;
      return one;
    }
    if (one.jacobian.size() > 0 && (i == 0 || total.jacobian.size() > 0))
      total.jacobian = i == 0 ? one.jacobian : Eigen::MatrixXd(one.jacobian * total.jacobian);
    else
      total.jacobian.resize(0, 0);
    total.next = std::move(one.next);
    total.period += one.period;
    total.step_length += one.step_length;
    total.energy_lost += one.energy_lost;
  }
  return total;
}

std::vector<Eigen::VectorXd> orbit_points(const StrideMap& map, const Eigen::VectorXd& x, int k) {
  std::vector<Eigen::VectorXd> points{x};
  while (static_cast<int>(points.size()) < k) {
    const StrideOutcome next = map(points.back());
    if (!next.ok) break;
    points.push_back(next.next);
  }
  return points;
}

double distance_to_nearest(const Eigen::VectorXd& x, const std::vector<Eigen::VectorXd>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points)
    if (p.size() == x.size()) best = std::min(best, (x - p).cwiseAbs().maxCoeff());
  return best;
}

}  // namespace pdw::analysis
