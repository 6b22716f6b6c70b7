#pragma once
// A walker's certificate: whether its gait is a fact.  A walker is certified when its free walk in
// ODE (from its own start) is periodic with some period k, Newton finds that orbit, every free
// Floquet multiplier lies inside the unit circle, the exact planar model (src/kneed) walks the same
// gait (same period, max |λ| and fixed point within tolerances), and the ODE verdict is the same at
// half the time step and at ten times the difference step.  Each check is kept with its numbers, so
// a walker that is not certified says which check failed and by how much.
//
// A walker with one implementation (a mechanism file: only the exact model simulates it; a rimless
// wheel; the simplest walker) gets the checks that apply to one model: periodic, orbit, stable, the
// exact Jacobian of the variational equations against central differences where the model has one
// (else the verdict at another difference step), and the same verdict at tighter integration
// settings.  The two models' agreement and the ODE walker's dt do not apply; the certificate lists
// them as such.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "analysis/gait_analysis.hpp"
#include "core/number_text.hpp"
#include "evolve/kneed_walk.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

struct CertifySettings {
  int steps = 150;  // heel strikes of each free walk analysed (pdw run's analysis)
  SimSettings sim;  // the ODE walker's nominal settings (dt 0.001, the analyser's)
  // The ODE walker (3D bodies, soft contacts, a time step) and the exact model (the planar
  // mechanism, ideal impulses) are two models of one mechanism; with Coulomb friction their
  // difference shrinks at first order in dt (docs/crosscheck.md).  At dt 0.001 the shipped walkers
  // whose gaits have the same period differ by at most 0.007 in max |λ| and 0.0010 in the fixed
  // point (docs/certify.md).  The tolerances sit 4× and 10× above that, and far below what tells two
  // gaits apart (0.2–0.5 in |λ|, 0.1 rad and more in the fixed point).
  double multiplier_tolerance = 0.03;   // | max|λ|_ODE − max|λ|_exact |
  double fixed_point_tolerance = 0.01;  // |x*_ODE − x*_exact|_inf, nearest phase [section units]
  // The settings the verdict must survive (docs/analysis.md: a fact survives dt and the
  // difference step).
  double dt_factor = 0.5;
  double fd_step_factor = 10.0;
  // A walker of one model only.  The verdict must survive integration tolerances × 0.01
  // (1e-12 → 1e-14) with the maximum step halved.  Central differences of step 1e-5 agree with the
  // exact Jacobian to their O(h²) truncation and the map's rounding / h (~1e-7, docs/kneed.md); a
  // Jacobian missing a saltation term is off by O(1).
  double tolerance_factor = 0.01;
  double max_step_factor = 0.5;
  double jacobian_step = 1e-5;        // [section units]
  double jacobian_tolerance = 1e-5;   // max |J_fd − J| / max(1, max |J|)
};

struct CertificateCheck {
  // periodic, orbit, stable, exact_period, exact_multipliers, exact_fixed_point, dt, fd_step; for a
  // walker of one model only: periodic, orbit, stable, jacobian (fd_step for a model without an
  // exact Jacobian), tolerances
  std::string name;
  bool passed = false;
  std::string detail;  // the numbers, in words
};

struct Certificate {
  CertifySettings settings;
  bool certified = false;
  std::vector<CertificateCheck> checks;  // in the order above, every one run
  // The ODE walk at the nominal settings (0 / NaN when unknown).
  int period = 0;
  int transient_steps = -1;
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();
  bool multipliers_reliable = false;  // they agree with a Jacobian at a quarter of the step (and so the "stable" check may pass)
  // The exact model's free walk.
  int exact_period = 0;
  double exact_max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double fixed_point_distance = std::numeric_limits<double>::quiet_NaN();
  // The ODE walk at dt × dt_factor and at fd_step × fd_step_factor.
  int dt_period = 0, fd_step_period = 0;
  double dt_max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double fd_step_max_multiplier = std::numeric_limits<double>::quiet_NaN();
  // A walker of one model only: the ODE figures above stay unknown, the exact ones are its model's
  // walk's; the checks that do not apply, each with why (passed is false: not run).
  bool exact_only = false;
  std::string only_model = "exact";             // certificate.json's "models": "exact", "rimless_wheel", "simplest"
  std::string only_model_words = "exact model";  // for the checks and the verdict
  std::vector<CertificateCheck> not_applicable;
  double jacobian_difference = std::numeric_limits<double>::quiet_NaN();  // max |J_fd − J| / max(1, |J|)
  double jacobian_norm = std::numeric_limits<double>::quiet_NaN();        // max |J|
  int tight_period = 0;  // the walk at the tighter settings
  double tight_max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double tight_fixed_point_distance = std::numeric_limits<double>::quiet_NaN();

  // Inline, so the writers of src/io take the value without the library that computes it.
  const CertificateCheck* first_failure() const {  // null when certified
    for (const auto& c : checks)
      if (!c.passed) return &c;
    return nullptr;
  }
  // "certified: period 2, stable, max |λ| 0.17 (exact model 0.212)" or "not certified: exact_period: ..."
  std::string verdict_line() const {
    if (const CertificateCheck* f = first_failure()) return "not certified: " + f->name + ": " + f->detail;
    if (exact_only)
      return "certified: period " + std::to_string(exact_period) + ", stable, max |λ| " +
             significant_text(exact_max_multiplier, 3) + " (" + only_model_words + "; the only one of this walker)";
    return "certified: period " + std::to_string(period) + ", stable, max |λ| " + significant_text(max_multiplier, 3) +
           " (exact model " + significant_text(exact_max_multiplier, 3) + ")";
  }
};

// Runs every check.  `nominal` (may be null): the ODE walk's analysis at settings.sim and
// settings.steps with walker_analysis_settings(), when the caller has it already.  Throws
// std::invalid_argument for settings out of range.
Certificate certify_walker(const Walker& walker, const CertifySettings& settings = {},
                           const analysis::GaitAnalysis* nominal = nullptr);

// A walker of one model (a mechanism file, a rimless wheel, the simplest walker): its walk from its
// own start, at the model's nominal settings and at tighter ones (tolerances × tolerance_factor,
// max step × max_step_factor), each of CertifySettings::steps strides.
struct ModelWalk {
  analysis::GaitSeries series;
  analysis::StrideMap map;
  std::optional<analysis::StrideMap> exact;  // the map filling its exact Jacobian, where the model has one
};
struct OneModel {
  std::string name;            // "exact", "rimless_wheel", "simplest" (certificate.json's "models")
  std::string words;           // "exact model": in the checks and the verdict
  std::string implementation;  // "a mechanism: the exact model only": why there is no ODE walker
  analysis::AnalysisSettings analysis;  // the model's analysis settings
  // Section coordinates 2 and 5 are a swing knee and its rate, one-sided when the knee rests on
  // its stop (the exact model's section).
  bool knee_on_stop_is_one_sided = false;
  ModelWalk nominal, tight;
  std::string tight_settings;  // the tighter settings in words: "tolerances 1e-14, max step 0.025"
};
// settings.sim, dt_factor and the two models' tolerances do not apply; fd_step_factor applies to a
// model without an exact Jacobian.
Certificate certify_one_model(const OneModel& model, const CertifySettings& settings = {});

}  // namespace pdw::evolve
