#include "analysis/jacobian_check.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/floquet.hpp"
#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string check_shown(double v) { return significant_text(v, 3); }

}  // namespace

std::string JacobianCheck::detail() const {
  if (!failure.empty()) return "the check at difference step " + check_shown(check_step) + " failed: " + failure;
  return "max |lambda| " + check_shown(max_modulus) + " at difference step " + check_shown(step) + ", " + check_shown(check_max_modulus) +
         " at " + check_shown(check_step) + ": they differ by " + check_shown(multiplier_difference) +
         (multiplier_difference <= tolerance ? " <= " : " > ") + "tolerance " + check_shown(tolerance) +
         ((max_modulus < 1.0) != (check_max_modulus < 1.0) ? " and lie on either side of 1" : "") +
         " (Jacobians differ by " + check_shown(jacobian_difference) + " relative)";
}

JacobianCheck check_jacobian(const StrideMap& map, const FixedPointResult& fp, int k, const AnalysisSettings& settings) {
  JacobianCheck c;
  c.tolerance = settings.jacobian_check_tolerance;
  c.step = fp.jacobian_steps.empty() ? settings.finite_difference_step
                                     : *std::max_element(fp.jacobian_steps.begin(), fp.jacobian_steps.end());
  AnalysisSettings finer = settings;
  finer.finite_difference_step = c.step * settings.jacobian_check_factor;
  c.check_step = finer.finite_difference_step;
  const FloquetMultipliers at_step = floquet_multipliers(fp.jacobian, settings);
  const JacobianResult again = finite_difference_jacobian(map, fp.fixed_point, k, finer);
  c.strides = again.strides;
  if (!again.ok) {
    c.failure = again.failure;
    return c;
  }
  const FloquetMultipliers at_check = floquet_multipliers(again.jacobian, settings);
  if (!at_step.ok || !at_check.ok) {
    c.failure = at_step.ok ? at_check.failure : at_step.failure;
    return c;
  }
  c.max_modulus = at_step.max_modulus;
  c.check_max_modulus = at_check.max_modulus;
  c.multiplier_difference = std::abs(c.max_modulus - c.check_max_modulus);
  const double scale = std::max(again.jacobian.cwiseAbs().rowwise().sum().maxCoeff(), 1e-300);
  c.jacobian_difference = (fp.jacobian - again.jacobian).cwiseAbs().rowwise().sum().maxCoeff() / scale;
  c.reliable = c.multiplier_difference <= c.tolerance && (c.max_modulus < 1.0) == (c.check_max_modulus < 1.0);
  return c;
}

}  // namespace pdw::analysis
