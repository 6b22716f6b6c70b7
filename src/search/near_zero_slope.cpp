#include "search/near_zero_slope.hpp"

#include <algorithm>
#include <stdexcept>

#include "analysis/periodic_orbit.hpp"
#include "core/number_text.hpp"

namespace pdw::search {
namespace {

struct Solve {
  bool ok = false;
  analysis::FixedPointResult orbit;
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();
  std::string why;
};

Solve solve_at(const analysis::StrideMapFamily& family, double slope, const Eigen::VectorXd& guess, int period,
               const LowEndSettings& settings) {
  Solve s;
  const analysis::StrideMap map = family.at(slope);
  analysis::StrideMap differentiated;
  if (family.differentiated) differentiated = family.differentiated(slope);
  analysis::PeriodicOrbit o =
      analysis::periodic_orbit(map, guess, period, settings.analysis, family.differentiated ? &differentiated : nullptr);
  s.orbit = std::move(o.newton);
  if (!o.found()) {
    s.why = o.failure;
    return s;
  }
  s.max_multiplier = o.multipliers.max_modulus;
  if (settings.stable_only && !(s.max_multiplier < 1.0)) {
    s.why = "unstable: max |λ| " + significant_text(s.max_multiplier, 4);
    return s;
  }
  s.ok = true;
  return s;
}

}  // namespace

LowEnd low_end_of_branch(const analysis::StrideMapFamily& family, double slope, const Eigen::VectorXd& guess, int period,
                         const LowEndSettings& settings) {
  if (period < 1) throw std::invalid_argument("low_end_of_branch: period " + std::to_string(period) + ", expected >= 1");
  if (!(settings.step > 0.0) || !(settings.tolerance > 0.0))
    throw std::invalid_argument("low_end_of_branch: step " + significant_text(settings.step, 3) + " and tolerance " +
                                significant_text(settings.tolerance, 3) + " must be > 0");
  if (settings.floor > slope)
    throw std::invalid_argument("low_end_of_branch: floor " + significant_text(settings.floor, 6) + " is above the slope " +
                                significant_text(slope, 6));
  LowEnd end;
  Solve here = solve_at(family, slope, guess, period, settings);
  ++end.newton_solves;
  if (!here.ok) {
    end.why = here.why;
    return end;
  }
  end.found = true;
  double at = slope;
  double step = settings.step;
  while (step >= settings.tolerance && at > settings.floor) {
    const double trial = std::max(settings.floor, at - step);
    Solve next = solve_at(family, trial, here.orbit.fixed_point, period, settings);
    ++end.newton_solves;
    if (next.ok) {
      at = trial;
      here = std::move(next);
    } else {
      end.lost_at = trial;
      end.why = next.why;
      step /= 2.0;
    }
  }
  end.slope = at;
  end.reached_floor = at <= settings.floor;
  if (end.reached_floor) end.lost_at = std::numeric_limits<double>::quiet_NaN(), end.why.clear();
  end.orbit = here.orbit.fixed_point;
  end.max_multiplier = here.max_multiplier;
  end.cycle_length = here.orbit.cycle_length;
  end.cycle_energy_lost = here.orbit.cycle_energy_lost;
  return end;
}

}  // namespace pdw::search
