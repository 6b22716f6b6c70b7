#pragma once
// Where an evolution run keeps what it makes.  The experiment (evolution_run.hpp) is plain
// functions; everything it leaves behind, and the checkpoint it resumes from, goes through this
// interface, so the same run can be kept in a folder of files (io/run_folder.hpp) or in memory
// (tests).  A run has phases, each one GA run with its own checkpoint, named like paths: "" for
// the run itself, "refine" for the paper's final step, "slope-0.1" for a slope-curriculum step and
// "slope-0.1/refine" for that step's final step.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "evolve/certify.hpp"
#include "evolve/experiment_config.hpp"
#include "evolve/robustness.hpp"
#include "ga/state.hpp"
#include "model/walker.hpp"

namespace pdw::evolve {

// The walker a phase chose, and how it was chosen.
struct Winner {
  Walker walker;
  double fitness = 0.0;
  bool robust = false;                // it passed the robustness check (and was certified, when required)
  RobustnessCheck robustness;        // of the chosen walker
  std::optional<Certificate> certificate;  // of the chosen walker, when the config requires one
  std::size_t candidates_checked = 0;
  int candidates_rejected = 0;
  // After the paper's final step: whether its walker passed the check, and its steps.
  struct Refined {
    bool robust = false;
    int steps = 0;
  };
  std::optional<Refined> refined;
  std::optional<std::size_t> curriculum_step;  // the slope-curriculum step it belongs to
  std::optional<bool> reached;                 // false: the step stalled and this is its best anyway
};

// One row of a slope curriculum: the step's slope and bounds, the generations it took and whether
// its best walker counted as walking there.
struct CurriculumStep {
  double slope = 0.0;
  double push_max = 0.0;  // the evolved push's bound, or the fixed push
  double theta_max = 0.0;
  std::size_t generations = 0;
  int best_steps = 0;
  bool reached = false;
};

// A run's config as saved, and the keys added since (resume_check.hpp's keys_added_later) that
// it lacks: a run made by a pdw before them.
struct SavedConfig {
  ExperimentConfig config;
  std::vector<std::string> lacks;
};

class RunStore {
 public:
  virtual ~RunStore() = default;

  // The effective config, once at the start.
  virtual void save_config(const ExperimentConfig& config) = 0;
  // The config saved last, if any: what a resumed run was made with (evolve/resume_check.hpp).
  virtual std::optional<SavedConfig> load_config() = 0;
  // Where the config is kept, for messages.
  virtual std::string config_name() const = 0;
  // The state saved last for `phase`, if any.
  virtual std::optional<ga::GaState> load_checkpoint(const std::string& phase) = 0;
  // After generation 0 and every later one (wall_seconds: how long it took), and once on resuming
  // (no wall time): what is needed to resume from here.
  virtual void save_generation(const std::string& phase, const ga::GaState& state,
                               std::optional<double> wall_seconds) = 0;
  // The phase's chosen walker, with the config of the phase and its final population.
  virtual void save_winner(const std::string& phase, const Winner& winner, const ga::GaState& state,
                           const ExperimentConfig& config) = 0;
  // The slope curriculum's steps so far (rewritten whole after each step).
  virtual void save_curriculum(const std::vector<CurriculumStep>& steps) = 0;
  // The winner saved for `phase` becomes the run's own.
  virtual void promote_winner(const std::string& phase) = 0;

  // Where the phase's checkpoint and winner are kept, for messages (a file's path).
  virtual std::string checkpoint_name(const std::string& phase) const = 0;
  virtual std::string winner_name(const std::string& phase) const = 0;
};

}  // namespace pdw::evolve
