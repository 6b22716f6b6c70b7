#include "analysis/section_basin.hpp"

#include <Eigen/SVD>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string basin_text(double v) { return significant_text(v, 6); }

enum class Fate { converged, fell, undecided };

Fate walk_from(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, Eigen::VectorXd x, const SectionBasinSettings& s) {
  for (int k = 0; k < s.max_steps; ++k) {
    const StrideOutcome o = map(x);
    if (!o.ok || !o.next.allFinite()) return Fate::fell;
    x = o.next;
    if (distance_to_nearest(x, orbit) <= s.tolerance) return Fate::converged;
  }
  return Fate::undecided;
}

}  // namespace

SectionBasin section_basin(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, const Eigen::MatrixXd& jacobian,
                           const SectionBasinSettings& s) {
  if (orbit.empty()) throw std::invalid_argument("basin: the orbit has no points");
  const Eigen::Index n = orbit[0].size();
  if (jacobian.rows() != n || jacobian.cols() != n)
    throw std::invalid_argument("basin: a " + std::to_string(jacobian.rows()) + " x " + std::to_string(jacobian.cols()) +
                                " Jacobian for a section of dimension " + std::to_string(n));
  if (!(s.half_width > 0 && std::isfinite(s.half_width)))
    throw std::invalid_argument("basin: half-width " + basin_text(s.half_width) + ", expected > 0 [section units]");
  if (s.samples < 1) throw std::invalid_argument("basin: " + std::to_string(s.samples) + " samples, expected >= 1");
  if (s.max_steps < 1) throw std::invalid_argument("basin: max_steps " + std::to_string(s.max_steps) + ", expected >= 1");
  if (!(s.tolerance > 0)) throw std::invalid_argument("basin: tolerance " + basin_text(s.tolerance) + ", expected > 0");
  if (!(s.confidence > 0 && s.confidence < 1)) throw std::invalid_argument("basin: confidence " + basin_text(s.confidence) + ", expected in (0, 1)");

  SectionBasin b;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullU);
  const Eigen::VectorXd sigma = svd.singularValues();
  int r = 0;
  while (r < sigma.size() && sigma(r) > s.rank_tolerance * sigma(0)) ++r;
  if (r == 0) r = static_cast<int>(n);  // a map that forgets everything at once: every direction is free
  b.dimension = r;
  b.directions = svd.matrixU().leftCols(r);
  b.samples = s.samples;
  std::mt19937_64 bits(s.seed);
  const auto uniform = [&] { return static_cast<double>(bits() >> 11) * 0x1.0p-53; };  // [0, 1)
  for (int i = 0; i < s.samples; ++i) {
    Eigen::VectorXd u(r);
    for (int j = 0; j < r; ++j) u(j) = s.half_width * (2.0 * uniform() - 1.0);
    switch (walk_from(map, orbit, orbit[0] + b.directions * u, s)) {
      case Fate::converged: ++b.converged; break;
      case Fate::fell: ++b.fell; break;
      default: ++b.undecided;
    }
  }
  // Wilson score interval.
  const double nn = s.samples, p = b.converged / nn;
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * s.confidence);
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  b.share = p;
  b.lower = std::max(0.0, centre - half);
  b.upper = std::min(1.0, centre + half);
  return b;
}

}  // namespace pdw::analysis
