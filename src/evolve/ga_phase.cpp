#include "evolve/ga_phase.hpp"

#include <chrono>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/field_error.hpp"
#include "evolve/walker_metrics.hpp"
#include "evolve/walker_problem.hpp"
#include "ga/algorithm.hpp"
#include "ga/thread_evaluator.hpp"

namespace pdw::evolve {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

std::unique_ptr<ga::Evaluator> make_evaluator(const RunOptions& options, const WalkerProblem& problem, std::size_t threads) {
  if (options.evaluator) return options.evaluator(problem, threads);
  return std::make_unique<ga::ThreadEvaluator>(problem, threads);
}

ga::GaState run_phase(const ga::Problem& problem, const ga::GaSettings& settings, ga::Evaluator& evaluator,
                      RunStore& store, const std::string& phase, std::uint64_t seed, const RunOptions& options,
                      const std::function<ga::GaState()>& start,
                      const std::function<bool(const ga::GaState&)>& stop) {
  std::optional<ga::GaState> resumed;
  if (options.resume) resumed = store.load_checkpoint(phase);
  ga::GaState state;
  if (resumed) {
    state = std::move(*resumed);
    if (state.seed != seed)
      throw FieldRefused(field("resume") + ": checkpoint '" + store.checkpoint_name(phase) + "' was made with seed " +
                               std::to_string(state.seed) + ", the config says " + std::to_string(seed));
    store.save_generation(phase, state, std::nullopt);
  } else {
    const auto s0 = Clock::now();
    state = start();
    store.save_generation(phase, state, seconds_since(s0));
  }
  const auto t0 = Clock::now();
  const std::size_t first = state.generation;
  const std::uint64_t evals0 = state.evaluations;
  while (!ga::finished(settings, state) && !(stop && stop(state))) {
    const auto g0 = Clock::now();
    ga::next_generation(problem, settings, state, evaluator);
    store.save_generation(phase, state, seconds_since(g0));
    if (!options.on_generation) continue;
    const double elapsed = seconds_since(t0);
    const double rate = elapsed > 0 ? static_cast<double>(state.evaluations - evals0) / elapsed : 0.0;
    const double per_generation = elapsed / static_cast<double>(state.generation - first);
    options.on_generation({phase, state, settings.generations, rate,
                           per_generation * static_cast<double>(settings.generations - state.generation)});
  }
  evaluator.discard_speculation();  // stopped early: the next generation's guesses are not wanted
  if (options.on_phase_end) options.on_phase_end(phase);
  return state;
}

std::string GenerationProgress::line() const {
  const auto& h = state.history.back();
  std::ostringstream s;
  s << std::setprecision(4) << (phase.empty() ? "" : phase + " ") << "gen " << state.generation << "/" << generations
    << "  stage " << h.stage_name << "  best " << h.best << "  mean " << h.mean << "  best steps " << best_steps(state)
    << "  " << std::setprecision(3) << evaluations_per_second << " evals/s  ETA " << static_cast<int>(eta_seconds) << " s";
  return s.str();
}

}  // namespace pdw::evolve
