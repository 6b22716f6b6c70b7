#include "analysis/periodic_orbit.hpp"

namespace pdw::analysis {

PeriodicOrbit periodic_orbit(const StrideMap& map, const Eigen::VectorXd& guess, int k, const AnalysisSettings& settings,
                             const StrideMap* differentiated) {
  PeriodicOrbit o;
  o.newton = find_fixed_point(map, guess, k, settings, differentiated);
  if (!o.newton.converged) {
    o.failure = "no period-" + std::to_string(k) + " orbit: " + o.newton.failure;
    return o;
  }
  o.multipliers = floquet_multipliers(o.newton.jacobian, settings);
  if (!o.multipliers.ok) o.failure = "multipliers: " + o.multipliers.failure;
  return o;
}

}  // namespace pdw::analysis
