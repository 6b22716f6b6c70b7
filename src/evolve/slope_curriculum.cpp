#include "evolve/slope_curriculum.hpp"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "evolve/evolution_run.hpp"
#include "evolve/final_step.hpp"
#include "evolve/seeding.hpp"
#include "evolve/walker_metrics.hpp"
#include "evolve/winner.hpp"

namespace pdw::evolve {
namespace {

// The config of step i: its slope and bounds, and its generations.
ExperimentConfig step_config(const ExperimentConfig& config, std::size_t i) {
  const auto& cur = config.curriculum;
  ExperimentConfig c = config;
  c.problem.slope = cur.slopes[i];
  if (!cur.push_max.empty()) c.problem.push_max = cur.push_max[i];
  if (!cur.theta_max.empty()) c.problem.theta_max = cur.theta_max[i];
  c.ga.generations = cur.generations_per_slope;
  return c;
}

}  // namespace

std::string curriculum_phase(const SlopeCurriculum& cur, std::size_t i) {
  std::ostringstream name;
  name << "slope-" << std::setprecision(6) << cur.slopes[i];
  if (!cur.push_max.empty()) name << "-push-" << cur.push_max[i];
  if (!cur.theta_max.empty()) name << "-theta-" << cur.theta_max[i];
  return name.str();
}

EvolveOutcome run_slope_curriculum(const ExperimentConfig& config, RunStore& store, const RunOptions& options) {
  const auto& cur = config.curriculum;
  std::vector<CurriculumStep> steps;
  std::optional<ga::GaState> previous;
  EvolveOutcome result;
  const ga::Bounds allowed = widest_bounds(config);
  for (std::size_t i = 0; i < cur.slopes.size(); ++i) {
    const ExperimentConfig c = step_config(config, i);
    const WalkerProblem problem(c.problem);
    const auto evaluator = make_evaluator(options, problem, c.threads);
    const std::string phase = curriculum_phase(cur, i);
    RobustnessCache checked;
    const auto reached = [&](const ga::GaState& s) {
      return best_steps(s) >= cur.advance_steps && (!cur.advance_robust || choose_robust(problem, s, c, &checked).robust);
    };
    const ga::GaState state = run_phase(problem, c.ga, *evaluator, store, phase, c.seed, options, [&] {
      return first_population(problem, c, *evaluator, previous ? &*previous : nullptr, allowed);
    }, reached);
    const bool ok = reached(state);
    steps.push_back({c.problem.slope, c.problem.evolve_push ? c.problem.push_max : c.problem.fixed_push,
                     c.problem.theta_max, state.generation, best_steps(state), ok});
    store.save_curriculum(steps);
    if (!ok) {  // keep the stalled step's best too (robustness-checked, no refinement)
      Winner stalled;
      stalled.curriculum_step = i;
      stalled.reached = false;
      store.save_winner(phase, winner_from(problem, choose_robust(problem, state, c, &checked), stalled), state, c);
      if (i == 0) {
        std::ostringstream s;
        s << "slope curriculum: no walker " << (cur.advance_robust ? "passed the robustness check with " : "reached ")
          << cur.advance_steps << " steps at the first slope " << cur.slopes[0] << " (its best walker: "
          << store.winner_name(phase) << ")";
        throw std::runtime_error(s.str());
      }
      break;
    }
    Winner step;
    step.curriculum_step = i;
    const Winner w = finish_phase(c, problem, state, store, phase, options, step, &checked);
    result = {phase, w.walker, w.robust, w.robustness.nominal_steps, w.certificate};
    previous = state;
  }
  store.promote_winner(result.phase);
  return result;
}

}  // namespace pdw::evolve
