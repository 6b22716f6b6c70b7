#include "evolve/certify.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "analysis/fixed_point.hpp"
#include "analysis/verdict.hpp"
#include "core/number_text.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_stride_map.hpp"
#include "kneed/from_genes.hpp"

namespace pdw::evolve {
namespace {

std::string num(double v) { return std::isfinite(v) ? significant_text(v, 3) : "unknown"; }

bool orbit_found(const analysis::GaitAnalysis& g) {
  return g.fixed_point && g.fixed_point->converged && g.multipliers && g.multipliers->ok;
}

double max_multiplier(const analysis::GaitAnalysis& g) {
  return orbit_found(g) ? g.multipliers->max_modulus : std::numeric_limits<double>::quiet_NaN();
}

// "period 2" / "not periodic (nearest k = 2, spread 3e-05)" / "fell after 12 steps (...)"
std::string walk_words(const analysis::GaitAnalysis& g) {
  if (g.outcome == analysis::GaitOutcome::periodic) return "period " + std::to_string(g.period);
  if (g.outcome == analysis::GaitOutcome::fell)
    return "fell after " + std::to_string(g.series.steps()) + (g.series.steps() == 1 ? " step (" : " steps (") +
           g.series.failure + ")";
  double spread = std::numeric_limits<double>::infinity();
  int k = 0;
  for (std::size_t i = 0; i < g.tail_spreads.size(); ++i)
    if (g.tail_spreads[i] < spread) spread = g.tail_spreads[i], k = static_cast<int>(i) + 1;
  return "not periodic within " + num(g.settings.periodicity_tolerance) + " (nearest k = " + std::to_string(k) +
         ", spread " + num(spread) + ")";
}

// Finite-difference multipliers that moved when the step was quartered (analysis/jacobian_check.hpp).
std::string unreliable(const analysis::GaitAnalysis& g) { return "multipliers unreliable: " + g.jacobian_check->detail(); }

// The ODE verdict at other numerical settings: the same period, an orbit, and the same stability.
CertificateCheck same_verdict(const std::string& name, const std::string& what, const analysis::GaitAnalysis& nominal,
                              const analysis::GaitAnalysis& other) {
  const bool stable = analysis::judge(other).stable, nominal_stable = analysis::judge(nominal).stable;
  CertificateCheck c{name, false, what + ": " + walk_words(other)};
  if (orbit_found(other)) c.detail += ", max |λ| " + num(max_multiplier(other)) + (stable ? " (stable)" : " (not stable)");
  else c.detail += ", no orbit";
  if (!other.multipliers_reliable()) c.detail += " (" + unreliable(other) + ")";
  c.passed = nominal.outcome == analysis::GaitOutcome::periodic && other.outcome == analysis::GaitOutcome::periodic &&
             other.period == nominal.period && orbit_found(other) && stable == nominal_stable;
  if (!c.passed && nominal.outcome == analysis::GaitOutcome::periodic)
    c.detail += "; nominal: period " + std::to_string(nominal.period) + (nominal_stable ? ", stable" : ", not stable");
  return c;
}

// periodic, orbit, stable: the walk of `model` ("ODE", "exact model").
void add_walk_checks(Certificate& c, const std::string& model, const analysis::GaitAnalysis& g, int steps) {
  const bool periodic = g.outcome == analysis::GaitOutcome::periodic;
  c.checks.push_back({"periodic", periodic, model + " free walk of " + std::to_string(steps) + " steps: " + walk_words(g)});
  std::string orbit = "Newton on P^" + std::to_string(g.orbit_period) + ": ";
  if (!g.fixed_point) orbit += periodic ? "not run" : "not run (no period)";
  else if (!g.fixed_point->converged) orbit += "did not converge (" + g.fixed_point->failure + ")";
  else orbit += "converged, residual " + num(g.fixed_point->residual);
  c.checks.push_back({"orbit", periodic && orbit_found(g), orbit});
  const analysis::PeriodicityVerdict verdict = analysis::judge(g);
  std::string stable = orbit_found(g) ? "max |λ| " + num(max_multiplier(g)) : "no multipliers";
  if (!g.multipliers_reliable()) stable += " (" + unreliable(g) + ")";
  if (!g.inconsistency.empty()) stable += " (inconsistent: " + g.inconsistency + ")";
  c.checks.push_back({"stable", verdict.stable, stable + (verdict.stable ? " < 1" : "")});
}

// A model's walk and its stride maps, plain and (where the model has one) differentiated.
struct ExactAnalysis {
  analysis::StrideMap map;
  std::optional<analysis::StrideMap> jacobian;
  analysis::GaitAnalysis walk;
};

ExactAnalysis analyse_model_walk(const ModelWalk& w, const analysis::AnalysisSettings& settings) {
  ExactAnalysis a{w.map, w.exact, {}};
  a.walk = analysis::analyse_gait(w.series, &a.map, settings, a.jacobian ? &*a.jacobian : nullptr);
  return a;
}

ExactAnalysis analyse_exact(const KneedWalker& walker, int steps) {
  return analyse_model_walk({kneed_gait_series(walker, steps), kneed_section_map(walker), kneed_section_jacobian(walker)},
                            analysis::AnalysisSettings{});
}

// The exact model's free walk from the walker's own start (section 4), with the exact Jacobian.
struct ExactWalk {
  std::optional<analysis::GaitAnalysis> analysis;
  analysis::StrideMap map;
  std::string failure;  // why there is no walk (a start the exact model cannot take)
};

ExactWalk exact_walk(const Walker& walker, int steps) {
  ExactWalk w;
  try {
    const KneedWalker k{kneed::mechanism_from_walker(walker), {kneed::initial_state(walker), false}, {}};
    ExactAnalysis a = analyse_exact(k, steps);
    w.map = std::move(a.map);
    w.analysis = std::move(a.walk);
  } catch (const std::invalid_argument& e) {
    w.failure = e.what();
  }
  return w;
}

void validate(const CertifySettings& s) {
  auto bad = [](const std::string& field, double v, const std::string& expected) {
    throw std::invalid_argument("certify settings: " + field + " = " + significant_text(v, 6) + ", expected " + expected);
  };
  if (s.steps < 1) bad("steps", s.steps, ">= 1");
  if (!(s.multiplier_tolerance > 0)) bad("multiplier_tolerance", s.multiplier_tolerance, "> 0");
  if (!(s.fixed_point_tolerance > 0)) bad("fixed_point_tolerance", s.fixed_point_tolerance, "> 0");
  if (!(s.dt_factor > 0 && s.dt_factor != 1)) bad("dt_factor", s.dt_factor, "> 0 and not 1");
  if (!(s.fd_step_factor > 0 && s.fd_step_factor != 1)) bad("fd_step_factor", s.fd_step_factor, "> 0 and not 1");
  if (!(s.tolerance_factor > 0 && s.tolerance_factor < 1)) bad("tolerance_factor", s.tolerance_factor, "within (0, 1)");
  if (!(s.max_step_factor > 0 && s.max_step_factor <= 1)) bad("max_step_factor", s.max_step_factor, "within (0, 1]");
  if (!(s.jacobian_step > 0)) bad("jacobian_step", s.jacobian_step, "> 0");
  if (!(s.jacobian_tolerance > 0)) bad("jacobian_tolerance", s.jacobian_tolerance, "> 0");
}

// The section's knee coordinates (swing_knee and its rate) when the knee rests on its stop: a
// one-sided coordinate there, whose exact column is the branch that keeps it on the stop
// (kneed/stride_map.hpp) while a difference of −h would start it past the stop.
constexpr int swing_knee = 2, swing_knee_rate = 5;
bool knee_on_stop(const Eigen::VectorXd& x, int j) {
  return (j == swing_knee || j == swing_knee_rate) && x(swing_knee) == 0.0 && x(swing_knee_rate) == 0.0;
}

// The exact Jacobian of P^k at the orbit against central differences of the plain map.
CertificateCheck jacobian_check(Certificate& c, const ExactAnalysis& a, bool knee_stop, const CertifySettings& s) {
  CertificateCheck check{"jacobian", false, "no orbit"};
  if (!orbit_found(a.walk)) return check;
  const Eigen::VectorXd& x = a.walk.fixed_point->fixed_point;
  const int k = a.walk.orbit_period;
  const analysis::JacobianResult exact = analysis::exact_jacobian(*a.jacobian, x, k);
  if (!exact.ok) return {"jacobian", false, "the exact Jacobian failed: " + exact.failure};
  double difference = 0.0;
  int left_out = 0;
  for (int j = 0; j < x.size(); ++j) {
    if (knee_stop && knee_on_stop(x, j)) {
      ++left_out;
      continue;
    }
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(x.size(), j) * s.jacobian_step;
    const analysis::StrideOutcome plus = analysis::iterate_stride(a.map, x + e, k), minus = analysis::iterate_stride(a.map, x - e, k);
    if (!plus.ok || !minus.ok)
      return {"jacobian", false, "the difference of column " + std::to_string(j) + " failed: " + (plus.ok ? minus : plus).failure};
    const Eigen::VectorXd column = (plus.next - minus.next) / (2 * s.jacobian_step);
    difference = std::max(difference, (column - exact.jacobian.col(j)).cwiseAbs().maxCoeff());
  }
  c.jacobian_norm = exact.jacobian.cwiseAbs().maxCoeff();
  c.jacobian_difference = difference / std::max(1.0, c.jacobian_norm);
  check.passed = c.jacobian_difference <= s.jacobian_tolerance;
  check.detail = "exact J of P^" + std::to_string(k) + " against central differences (h " + num(s.jacobian_step) +
                 "): max |J_fd - J| " + num(difference) + ", max |J| " + num(c.jacobian_norm) + " (tolerance " +
                 num(s.jacobian_tolerance) + " x max(1, |J|))";
  if (left_out > 0) check.detail += "; " + std::to_string(left_out) + " one-sided columns (the swing knee on its stop) left out";
  return check;
}

// The same verdict with tighter integration: tolerances × tolerance_factor, max step × max_step_factor.
CertificateCheck tolerances_check(Certificate& c, const OneModel& m, const ExactAnalysis& nominal) {
  const ExactAnalysis t = analyse_model_walk(m.tight, m.analysis);
  c.tight_period = t.walk.period;
  c.tight_max_multiplier = max_multiplier(t.walk);
  if (orbit_found(nominal.walk) && orbit_found(t.walk) && t.walk.orbit_period == nominal.walk.orbit_period)
    c.tight_fixed_point_distance = analysis::distance_to_nearest(
        t.walk.fixed_point->fixed_point, analysis::orbit_points(nominal.map, nominal.walk.fixed_point->fixed_point, nominal.walk.orbit_period));
  CertificateCheck check = same_verdict("tolerances", "at " + m.tight_settings, nominal.walk, t.walk);
  check.detail += ", |x* - x*nominal| " + num(c.tight_fixed_point_distance);
  return check;
}

// The verdict of a model without an exact Jacobian at fd_step × fd_step_factor: its orbit and
// multipliers found again from the same walk.
CertificateCheck fd_step_check(Certificate& c, const OneModel& m, const ExactAnalysis& nominal, const CertifySettings& s) {
  analysis::AnalysisSettings coarse = m.analysis;
  coarse.finite_difference_step *= s.fd_step_factor;
  const analysis::GaitAnalysis at_fd = analysis::analyse_gait(nominal.walk.series, &nominal.map, coarse);
  c.fd_step_period = at_fd.period;
  c.fd_step_max_multiplier = max_multiplier(at_fd);
  return same_verdict("fd_step", "at fd-step " + num(coarse.finite_difference_step), nominal.walk, at_fd);
}

std::vector<CertificateCheck> not_applicable_to_one_model(const OneModel& m) {
  const std::string one = "the walker has one implementation (" + m.implementation + "), no ODE walker";
  std::vector<CertificateCheck> out = {
      {"exact_period", false, one + " to compare"},
      {"exact_multipliers", false, one + " to compare"},
      {"exact_fixed_point", false, one + " to compare"},
      {"dt", false, "the " + m.words + " has no time step (its events are located, its integrator's error controlled)"}};
  if (m.nominal.exact) out.push_back({"fd_step", false, "the " + m.words + "'s Jacobian is exact (variational equations), no difference step"});
  else out.push_back({"jacobian", false, "the " + m.words + " has no exact Jacobian (its multipliers come from central differences: fd_step)"});
  return out;
}

}  // namespace

Certificate certify_walker(const Walker& walker, const CertifySettings& settings, const analysis::GaitAnalysis* nominal) {
  validate(settings);
  Certificate c;
  c.settings = settings;
  const analysis::AnalysisSettings as = walker_analysis_settings();
  const analysis::GaitAnalysis ode = nominal ? *nominal : analyse_walker(walker, settings.sim, settings.steps, as);
  const bool periodic = ode.outcome == analysis::GaitOutcome::periodic;
  c.period = ode.period;
  c.transient_steps = ode.transient_steps;
  c.max_multiplier = max_multiplier(ode);
  c.multipliers_reliable = ode.multipliers_reliable();

  add_walk_checks(c, "ODE", ode, settings.steps);

  const ExactWalk exact = exact_walk(walker, settings.steps);
  if (exact.analysis) {
    const analysis::GaitAnalysis& e = *exact.analysis;
    c.exact_period = e.period;
    c.exact_max_multiplier = max_multiplier(e);
    c.checks.push_back({"exact_period", periodic && e.outcome == analysis::GaitOutcome::periodic && e.period == ode.period,
                        "exact model: " + walk_words(e) + ", ODE: " + walk_words(ode)});
    const double dl = std::fabs(c.max_multiplier - c.exact_max_multiplier);
    c.checks.push_back({"exact_multipliers", dl <= settings.multiplier_tolerance,
                        "max |λ| exact " + num(c.exact_max_multiplier) + ", ODE " + num(c.max_multiplier) + ", difference " +
                            num(dl) + " (tolerance " + num(settings.multiplier_tolerance) + ")"});
    if (orbit_found(ode) && orbit_found(e) && e.orbit_period == ode.orbit_period)
      c.fixed_point_distance = analysis::distance_to_nearest(
          ode.fixed_point->fixed_point, analysis::orbit_points(exact.map, e.fixed_point->fixed_point, e.orbit_period));
    c.checks.push_back({"exact_fixed_point", c.fixed_point_distance <= settings.fixed_point_tolerance,
                        "|x*ODE - x*exact| " + num(c.fixed_point_distance) + " (tolerance " +
                            num(settings.fixed_point_tolerance) + (std::isnan(c.fixed_point_distance) ? "; no common orbit)" : ")")});
  } else {
    for (const char* name : {"exact_period", "exact_multipliers", "exact_fixed_point"})
      c.checks.push_back({name, false, "the exact model cannot start this walker: " + exact.failure});
  }

  SimSettings fine = settings.sim;
  fine.dt *= settings.dt_factor;
  const analysis::GaitAnalysis at_dt = analyse_walker(walker, fine, settings.steps, as);
  c.dt_period = at_dt.period;
  c.dt_max_multiplier = max_multiplier(at_dt);
  c.checks.push_back(same_verdict("dt", "at dt " + num(fine.dt), ode, at_dt));
  analysis::AnalysisSettings coarse = as;
  coarse.finite_difference_step *= settings.fd_step_factor;
  // The same walk, its orbit and multipliers found again with the other difference step.
  const analysis::StrideMap map = walker_stride_map(walker, settings.sim);
  const analysis::GaitAnalysis at_fd = analysis::analyse_gait(ode.series, &map, coarse);
  c.fd_step_period = at_fd.period;
  c.fd_step_max_multiplier = max_multiplier(at_fd);
  c.checks.push_back(same_verdict("fd_step", "at fd-step " + num(coarse.finite_difference_step), ode, at_fd));

  c.certified = std::all_of(c.checks.begin(), c.checks.end(), [](const auto& k) { return k.passed; });
  return c;
}

Certificate certify_one_model(const OneModel& m, const CertifySettings& settings) {
  validate(settings);
  Certificate c;
  c.settings = settings;
  c.exact_only = true;
  c.only_model = m.name;
  c.only_model_words = m.words;
  const ExactAnalysis nominal = analyse_model_walk(m.nominal, m.analysis);
  c.exact_period = nominal.walk.period;
  c.transient_steps = nominal.walk.transient_steps;
  c.exact_max_multiplier = max_multiplier(nominal.walk);
  add_walk_checks(c, m.words, nominal.walk, settings.steps);
  c.checks.push_back(nominal.jacobian ? jacobian_check(c, nominal, m.knee_on_stop_is_one_sided, settings)
                                      : fd_step_check(c, m, nominal, settings));
  c.checks.push_back(tolerances_check(c, m, nominal));
  c.not_applicable = not_applicable_to_one_model(m);
  c.certified = std::all_of(c.checks.begin(), c.checks.end(), [](const auto& k) { return k.passed; });
  return c;
}

}  // namespace pdw::evolve
