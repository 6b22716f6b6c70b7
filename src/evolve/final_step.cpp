#include "evolve/final_step.hpp"

#include "ga/algorithm.hpp"

namespace pdw::evolve {
namespace {

std::string subphase(const std::string& phase, const std::string& name) { return phase.empty() ? name : phase + "/" + name; }

// Section 6: 20 clones of the best, refined on the mean hip displacement alone.
std::pair<WalkerProblem, ga::GaState> refine(const ExperimentConfig& config, const std::vector<double>& best,
                                             RunStore& store, const std::string& phase, const RunOptions& options) {
  WalkerProblemSettings ps = config.problem;
  ps.stages.push_back({config.refine.max_time, 0, config.refine.weights});
  WalkerProblem problem(ps);
  ga::GaSettings settings = ga::refinement_settings(static_cast<int>(ps.stages.size() - 1), config.refine.generations);
  settings.speculate = config.ga.speculate;
  const auto evaluator = make_evaluator(options, problem, config.threads);
  auto state = run_phase(problem, settings, *evaluator, store, phase, config.seed, options,
                         [&] { return ga::start_from_genome(problem, settings, best, config.seed, *evaluator); });
  return {std::move(problem), std::move(state)};
}

}  // namespace

Winner winner_from(const WalkerProblem& problem, const RobustChoice& choice, Winner base) {
  base.walker = problem.walker(choice.genes);
  base.fitness = choice.fitness;
  base.robust = choice.robust;
  base.robustness = choice.report;
  base.certificate = choice.certificate;
  base.candidates_checked = choice.checked;
  base.candidates_rejected = choice.rejected;
  return base;
}

Winner finish_phase(const ExperimentConfig& config, const WalkerProblem& problem, const ga::GaState& state,
                    RunStore& store, const std::string& phase, const RunOptions& options, Winner winner,
                    RobustnessCache* cache) {
  RobustChoice choice = choose_robust(problem, state, config, cache);
  if (config.refine.generations > 0) {
    auto [refine_problem, refined] = refine(config, choice.genes, store, subphase(phase, "refine"), options);
    const RobustChoice after = choose_robust(refine_problem, refined, config);
    winner.refined = Winner::Refined{after.robust, after.report.nominal_steps};
    if (after.robust) choice = after;
  }
  winner = winner_from(problem, choice, winner);
  store.save_winner(phase, winner, state, config);
  return winner;
}

}  // namespace pdw::evolve
