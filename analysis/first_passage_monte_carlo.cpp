#include "analysis/first_passage_monte_carlo.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

double chi2_quantile(double dof, double p) { return boost::math::quantile(boost::math::chi_squared(dof), p); }

}  // namespace

FirstPassageMonteCarlo first_passage_monte_carlo(const StrideMapFamily& family, const Eigen::VectorXd& start,
                                                 const RandomSlope& slope, const MonteCarloSettings& s) {
  validate(slope);
  if (s.walks < 1) throw std::invalid_argument("Monte Carlo: " + std::to_string(s.walks) + " walks, expected >= 1");
  if (s.max_steps < 1) throw std::invalid_argument("Monte Carlo: max_steps " + std::to_string(s.max_steps) + ", expected >= 1");
  if (!(s.confidence > 0 && s.confidence < 1))
    throw std::invalid_argument("Monte Carlo: confidence " + significant_text(s.confidence, 6) + ", expected in (0, 1)");
  FirstPassageMonteCarlo r;
  r.walks = s.walks;
  r.confidence = s.confidence;
  r.low = r.high = start;
  SlopeDraws draws(slope, s.seed);
  for (int w = 0; w < s.walks; ++w) {
    Eigen::VectorXd x = start;
    for (int k = 0; k < s.max_steps; ++k) {
      const StrideOutcome o = family.at(draws.next())(x);
      ++r.steps;
      if (!o.ok || !o.next.allFinite()) {
        ++r.falls;
        break;
      }
      x = o.next;
      r.low = r.low.cwiseMin(x);
      r.high = r.high.cwiseMax(x);
    }
  }
  const double steps = static_cast<double>(r.steps), a = 1.0 - s.confidence;
  const double inf = std::numeric_limits<double>::infinity();
  if (r.falls == 0) {
    r.mfpt = r.upper = inf;
    r.lower = 2.0 * steps / chi2_quantile(2.0, s.confidence);
    return r;
  }
  r.mfpt = steps / r.falls;
  r.lower = 2.0 * steps / chi2_quantile(2.0 * r.falls + 2.0, 1.0 - a / 2);
  r.upper = 2.0 * steps / chi2_quantile(2.0 * r.falls, a / 2);
  return r;
}

}  // namespace pdw::analysis
