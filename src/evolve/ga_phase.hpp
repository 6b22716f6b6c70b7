#pragma once
// One GA run of an experiment (a phase: the main run, a slope-curriculum step, the paper's final
// step), saved to the store after every generation so that a resumed run continues bit for bit.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "evolve/run_store.hpp"
#include "ga/evaluator.hpp"
#include "ga/problem.hpp"
#include "ga/settings.hpp"
#include "ga/state.hpp"

namespace pdw::evolve {

class WalkerProblem;

// Builds the evaluator of one GA run of `problem` (each phase has its own problem); `threads` is the
// config's thread count.  MPI evaluation (src/mpi) plugs in here.
using EvaluatorFactory = std::function<std::unique_ptr<ga::Evaluator>(const WalkerProblem& problem, std::size_t threads)>;

// What a phase reports after each generation it breeds.
struct GenerationProgress {
  const std::string& phase;
  const ga::GaState& state;
  std::size_t generations;        // the phase's last generation
  double evaluations_per_second;  // since the phase started (or resumed)
  double eta_seconds;             // to its last generation at that pace
  // For a progress display: "gen 3/60  stage walk  best 96.29  mean 2.106  best steps 100  55.1
  // evals/s  ETA 64 s", the phase's name first when it has one.
  std::string line() const;
};

struct RunOptions {
  bool resume = false;  // continue each phase from its checkpoint, when the store has one
  std::function<void(const GenerationProgress&)> on_generation;  // may be empty
  std::function<void(const std::string& phase)> on_phase_end;    // may be empty
  std::function<void(const std::string& note)> on_note;          // what the user should know, once; may be empty
  EvaluatorFactory evaluator;  // empty: a ga::ThreadEvaluator on `threads` threads
};

// The evaluator `options` asks for (a ThreadEvaluator when it names none).
std::unique_ptr<ga::Evaluator> make_evaluator(const RunOptions& options, const WalkerProblem& problem, std::size_t threads);

// Runs `phase` until the settings' generations are done or `stop` (may be empty) says so; `stop`
// is checked after every generation, so a resumed run stops where the uninterrupted one did.
// Generation 0 comes from `start`, or from the store's checkpoint when resuming (it must have the
// run's seed).
ga::GaState run_phase(const ga::Problem& problem, const ga::GaSettings& settings, ga::Evaluator& evaluator,
                      RunStore& store, const std::string& phase, std::uint64_t seed, const RunOptions& options,
                      const std::function<ga::GaState()>& start,
                      const std::function<bool(const ga::GaState&)>& stop = {});

}  // namespace pdw::evolve
