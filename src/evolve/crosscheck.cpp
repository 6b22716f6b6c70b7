#include "evolve/crosscheck.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/gait_analysis.hpp"
#include "core/number_text.hpp"
#include "sim/dt_range.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_stride_map.hpp"
#include "kneed/from_genes.hpp"

namespace pdw::evolve {
namespace {

KneedWalker exact_model_of(const Walker& walker) {
  try {
    KneedWalker k{kneed::mechanism_from_walker(walker), {kneed::initial_state(walker), false}, {}};
    kneed::validate(k.mechanism);
    return k;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("the exact model cannot represent this walker: ") + e.what());
  }
}

// The first heel strike of a walk from its start (a series of one step holds it at index 0).
Landing first_landing(const analysis::GaitSeries& series) {
  Landing l;
  // A walk that fell before its first heel strike holds only its start, at time 0.
  if (series.heel_strike_times.empty() || (series.fell && series.step_periods.empty() && series.heel_strike_times.front() <= 0.0)) {
    l.failure = "no heel strike from the start: " + series.failure;
    return l;
  }
  l.ok = true;
  l.period = series.heel_strike_times.front();
  l.section = series.sections.front();
  return l;
}

Landing landing_of(const analysis::StrideOutcome& o) {
  Landing l;
  l.ok = o.ok;
  if (!o.ok) {
    l.failure = o.failure;
    return l;
  }
  l.period = o.period;
  l.section = o.next;
  return l;
}

// The strides of a cycle from its fixed point: their periods (empty if one fails).
std::vector<double> step_periods(const analysis::StrideMap& map, Eigen::VectorXd x, int k) {
  std::vector<double> periods;
  for (int i = 0; i < k; ++i) {
    const analysis::StrideOutcome o = map(x);
    if (!o.ok) return {};
    periods.push_back(o.period);
    x = o.next;
  }
  return periods;
}

Cycle cycle_of(const analysis::FixedPointResult& r, const analysis::StrideMap& map, int k,
               const analysis::AnalysisSettings& settings) {
  Cycle c;
  c.period = k;
  if (!r.converged) {
    c.failure = "Newton on P^" + std::to_string(k) + " did not converge: " + r.failure;
    return c;
  }
  c.fixed_point = r.fixed_point;
  c.step_periods = step_periods(map, r.fixed_point, k);
  if (c.step_periods.empty()) {
    c.failure = "a stride of the cycle failed";
    return c;
  }
  const analysis::FloquetMultipliers m = analysis::floquet_multipliers(r.jacobian, settings);
  if (m.ok) c.max_multiplier = m.max_modulus;
  c.found = true;
  return c;
}

Cycle exact_cycle(const KneedWalker& k, const CrosscheckSettings& s) {
  const analysis::StrideMap map = kneed_section_map(k), jacobian = kneed_section_jacobian(k);
  const analysis::GaitAnalysis a = analysis::analyse_gait(kneed_gait_series(k, s.exact_steps), &map, s.exact_analysis, &jacobian);
  Cycle c;
  if (a.period < 1 || !a.fixed_point) {
    c.failure = a.series.fell ? "the exact model's walk fell: " + a.series.failure
                              : "the exact model's walk is not periodic within " + std::to_string(s.exact_steps) + " steps";
    return c;
  }
  return cycle_of(*a.fixed_point, map, a.period, s.exact_analysis);
}

double max_norm(const Eigen::VectorXd& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

Difference cycle_difference(const Cycle& ode, const Cycle& exact) {
  Difference d;
  if (!ode.found || !exact.found || ode.step_periods.size() != exact.step_periods.size()) return d;
  d.period = 0.0;
  for (std::size_t i = 0; i < exact.step_periods.size(); ++i)
    d.period = std::max(d.period, std::abs(ode.step_periods[i] - exact.step_periods[i]) / exact.step_periods[i]);
  d.section = max_norm(ode.fixed_point - exact.fixed_point) / max_norm(exact.fixed_point);
  return d;
}

std::vector<double> orders(const std::vector<OdeCrosscheck>& ode, double Difference::*quantity,
                           Difference OdeCrosscheck::*which) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < ode.size(); ++i)
    out.push_back(convergence_order(ode[i].dt, (ode[i].*which).*quantity, ode[i + 1].dt, (ode[i + 1].*which).*quantity));
  return out;
}

}  // namespace

void validate(const CrosscheckSettings& s) {
  if (s.dts.empty()) throw std::invalid_argument("crosscheck: no time step given (expected at least one dt > 0)");
  for (std::size_t i = 0; i < s.dts.size(); ++i) {
    const double dt = s.dts[i];
    // The range of every dt pdw takes (sim.dt's): 1e-9 ran for minutes, 0.5 pulled a joint apart.
    if (!(std::isfinite(dt) && dt >= min_dt && dt <= max_dt))
      throw std::invalid_argument("crosscheck: time step " + shortest_text(dt).value_or(exact_text(dt)) + ": expected a number in [" +
                                  message_text(min_dt) + ", " + message_text(max_dt) + "] (time units), the range of sim.dt");
    for (std::size_t j = 0; j < i; ++j)
      if (s.dts[j] == dt) throw std::invalid_argument("crosscheck: time step " + shortest_text(dt).value_or(exact_text(dt)) + " is given twice");
  }
  if (s.exact_steps < 2) throw std::invalid_argument("crosscheck: exact_steps = " + std::to_string(s.exact_steps) + ", expected >= 2");
  SimSettings sim = s.sim;
  sim.dt = s.dts.front();
  pdw::validate(sim);
  analysis::validate(s.exact_analysis);
  analysis::validate(s.ode_analysis);
}

CrosscheckSettings default_crosscheck_settings() {
  CrosscheckSettings s;
  s.ode_analysis = walker_analysis_settings();
  return s;
}

Difference relative_difference(const Landing& ode, const Landing& exact) {
  Difference d;
  if (!ode.ok || !exact.ok || ode.section.size() != exact.section.size()) return d;
  d.period = std::abs(ode.period - exact.period) / exact.period;
  d.section = max_norm(ode.section - exact.section) / max_norm(exact.section);
  return d;
}

double convergence_order(double dt_coarse, double difference_coarse, double dt_fine, double difference_fine) {
  if (!(difference_coarse > 0) || !(difference_fine > 0) || dt_coarse == dt_fine) return crosscheck_nan;
  return std::log(difference_coarse / difference_fine) / std::log(dt_coarse / dt_fine);
}

WalkerCrosscheck crosscheck_walker(const Walker& walker, const CrosscheckSettings& s) {
  validate(s);
  const KneedWalker k = exact_model_of(walker);
  WalkerCrosscheck out;
  out.coordinates = walker_section_coordinates();
  out.exact_first_step = first_landing(kneed_gait_series(k, 1));
  out.exact_cycle = exact_cycle(k, s);
  out.stride_start = out.exact_cycle.found ? out.exact_cycle.fixed_point : out.exact_first_step.section;
  const analysis::StrideMap exact_map = kneed_section_map(k);
  if (out.stride_start.size()) out.exact_stride = landing_of(exact_map(out.stride_start));
  for (const double dt : s.dts) {
    SimSettings sim = s.sim;
    sim.dt = dt;
    OdeCrosscheck o;
    o.dt = dt;
    o.first_step = first_landing(walker_gait_series(walker, sim, 1));
    const analysis::StrideMap map = walker_stride_map(walker, sim);
    if (out.stride_start.size()) o.stride = landing_of(map(out.stride_start));
    if (out.exact_cycle.found) {
      const int period = out.exact_cycle.period;
      o.cycle = cycle_of(analysis::find_fixed_point(map, out.exact_cycle.fixed_point, period, s.ode_analysis), map, period,
                         s.ode_analysis);
    } else {
      o.cycle.failure = "no exact cycle to compare with";
    }
    o.first_step_difference = relative_difference(o.first_step, out.exact_first_step);
    o.stride_difference = relative_difference(o.stride, out.exact_stride);
    o.cycle_difference = cycle_difference(o.cycle, out.exact_cycle);
    out.ode.push_back(std::move(o));
  }
  auto& r = out.orders;
  r.first_step_period = orders(out.ode, &Difference::period, &OdeCrosscheck::first_step_difference);
  r.first_step_section = orders(out.ode, &Difference::section, &OdeCrosscheck::first_step_difference);
  r.stride_period = orders(out.ode, &Difference::period, &OdeCrosscheck::stride_difference);
  r.stride_section = orders(out.ode, &Difference::section, &OdeCrosscheck::stride_difference);
  r.cycle_period = orders(out.ode, &Difference::period, &OdeCrosscheck::cycle_difference);
  r.cycle_section = orders(out.ode, &Difference::section, &OdeCrosscheck::cycle_difference);
  return out;
}

}  // namespace pdw::evolve
