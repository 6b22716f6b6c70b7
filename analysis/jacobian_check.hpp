#pragma once
// Whether finite-difference multipliers can be trusted.  A difference step inside the stride
// map's linear range gives the same Jacobian at h and at h/4 (central differences: they differ by
// ~(15/16) c h^2); a step past it, where the map bends or the order of its collisions changes,
// does not, and its multipliers are wrong without a sign.  So, as numerical codes do, the Jacobian
// at the converged fixed point is taken once more at h x jacobian_check_factor, and the
// multipliers are reliable when the largest free modulus moves by at most
// jacobian_check_tolerance and the two agree on which side of 1 it lies.  The reported
// multipliers stay those at h; the check only says whether to believe them.  Cost: one more
// Jacobian, 2n k strides, once.

#include <limits>
#include <string>

#include "analysis/fixed_point.hpp"
#include "analysis/settings.hpp"
#include "analysis/stride_map.hpp"

namespace pdw::analysis {

struct JacobianCheck {
  double step = 0.0;         // the difference step of the multipliers reported (the largest column's)
  double check_step = 0.0;   // the step of the check
  double max_modulus = std::numeric_limits<double>::quiet_NaN();        // largest free |lambda| at step
  double check_max_modulus = std::numeric_limits<double>::quiet_NaN();  // the same at check_step
  double multiplier_difference = std::numeric_limits<double>::quiet_NaN();  // |the two|
  double jacobian_difference = std::numeric_limits<double>::quiet_NaN();    // |J(step) - J(check)|_inf / |J(check)|_inf
  double tolerance = 0.0;
  bool reliable = false;
  std::string failure;       // the check's Jacobian or eigenvalues failed (then not reliable)
  int strides = 0;           // single steps the check simulated

  // "max |lambda| 0.97 at difference step 0.01, 0.49 at 0.0025: differ by 0.48 > tolerance 0.01"
  std::string detail() const;
};

// The check at a converged fixed point whose Jacobian came from finite differences.
JacobianCheck check_jacobian(const StrideMap& map, const FixedPointResult& fixed_point, int k,
                             const AnalysisSettings& settings);

}  // namespace pdw::analysis
