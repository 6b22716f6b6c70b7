#include "evolve/evolution_run.hpp"

#include <stdexcept>

#include "core/field_error.hpp"
#include "evolve/final_step.hpp"
#include "evolve/resume_check.hpp"
#include "evolve/seeding.hpp"
#include "evolve/walker_metrics.hpp"
#include "evolve/slope_curriculum.hpp"
#include "ga/algorithm.hpp"

namespace pdw::evolve {

namespace {

// Before anything is saved: a resume carries on with the settings the run was made with; those
// to go on with (`config`, but for the legacy settings of keys the run predates).
ExperimentConfig check_resume(const ExperimentConfig& config, RunStore& store, const RunOptions& options) {
  const std::optional<SavedConfig> saved = store.load_config();
  if (!saved) return config;  // nothing to resume: a fresh start
  const ResumeSettings settings = resume_settings(*saved, config);
  const std::vector<std::string> changed = settings_changed_since(settings.run, settings.now);
  if (!changed.empty()) {
    std::string list;
    for (const auto& c : changed) list += "\n  " + c;
    throw FieldRefused(field("resume") + ": the run was made with other settings (" + store.config_name() + "):" + list +
                       "\nresume it with its own settings, or start a new run in another folder");
  }
  if (options.on_note)
    for (const auto& note : settings.notes) options.on_note(note);
  return settings.now;
}

}  // namespace

EvolveOutcome run_evolution(const ExperimentConfig& given, RunStore& store, const RunOptions& options) {
  const ExperimentConfig config = options.resume ? check_resume(given, store, options) : given;
  store.save_config(config);
  if (!config.curriculum.slopes.empty()) return run_slope_curriculum(config, store, options);
  const WalkerProblem problem(config.problem);
  ga::validate(config.ga, problem);
  const auto evaluator = make_evaluator(options, problem, config.threads);
  const auto goal_reached = [&](const ga::GaState& s) { return config.goal_steps > 0 && best_steps(s) >= config.goal_steps; };
  const ga::GaState state = run_phase(problem, config.ga, *evaluator, store, "", config.seed, options, [&] {
    return first_population(problem, config, *evaluator, nullptr, problem.bounds());
  }, goal_reached);
  const Winner w = finish_phase(config, problem, state, store, "", options);
  return {"", w.walker, w.robust, w.robustness.nominal_steps, w.certificate};
}

}  // namespace pdw::evolve
