#pragma once
// The period-k orbit of any stride map from a guess, with its Floquet multipliers: Newton on P^k
// (fixed_point.hpp) and the eigenvalues of the Jacobian it ends with (floquet.hpp), the two steps
// every search that scores a gait's orbit takes (the stability score, the frontier's and the mass
// distribution's objectives, a branch's low end).  What a caller asks of the orbit (stable, settled
// on, of another period) and how it words a failure stay the caller's.

#include <Eigen/Core>
#include <string>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/settings.hpp"
#include "analysis/stride_map.hpp"

namespace pdw::analysis {

struct PeriodicOrbit {
  FixedPointResult newton;         // the orbit's point, its Jacobian, the cycle's time, length and energy
  FloquetMultipliers multipliers;  // of newton.jacobian; computed only when Newton converged
  // Why the orbit was not found: "no period-k orbit: NEWTON'S FAILURE" or "multipliers: EIGENSOLVER'S".
  std::string failure;
  bool found() const { return newton.converged && multipliers.ok; }
};

// Newton and the multipliers with the same `settings`; `differentiated` as find_fixed_point's.
PeriodicOrbit periodic_orbit(const StrideMap& map, const Eigen::VectorXd& guess, int k, const AnalysisSettings& settings,
                             const StrideMap* differentiated = nullptr);

}  // namespace pdw::analysis
