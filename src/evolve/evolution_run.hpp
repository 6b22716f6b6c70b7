#pragma once
// An evolution run, the experiment of the paper's sections 5-6 (and the slope curriculum beyond
// it): the GA on the walker problem, saved after every generation, then the best candidates ranked
// by the robustness check.  Everything it makes goes to the RunStore; nothing here touches a file.

#include <optional>
#include <string>

#include "evolve/certify.hpp"
#include "evolve/experiment_config.hpp"
#include "evolve/ga_phase.hpp"
#include "evolve/run_store.hpp"
#include "model/walker.hpp"

namespace pdw::evolve {

struct EvolveOutcome {
  std::string phase;   // whose winner is the run's ("" or the steepest curriculum step)
  Walker walker;       // the run's winner
  bool robust = false;
  int best_steps = 0;  // the winner's steps in the robustness check's nominal run
  std::optional<Certificate> certificate;  // the winner's, when the config requires one
};

// Throws std::invalid_argument for settings that do not fit the problem, std::runtime_error for a
// start walker outside the ranges, a resume with another seed, or a curriculum stalled at its first
// slope.  A resume goes on with `config`'s settings, which must be the run's (resume_check.hpp),
// but for the legacy settings of a key the run predates (said through options.on_note).
EvolveOutcome run_evolution(const ExperimentConfig& config, RunStore& store, const RunOptions& options = {});

}  // namespace pdw::evolve
