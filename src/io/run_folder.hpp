#pragma once
// An evolution run kept in a folder (evolve::RunStore as files).  Phase P lives in DIR/P:
//   checkpoint.json   the GA state after the last generation (io/ga_checkpoint.hpp), for --resume
//   evolution.csv     one row per generation (io/evolution_csv.hpp)
//   timing.csv        generation,wall_seconds (generation 0 = the initial population); carried
//                     on by a resume, the one file that differs between identical runs
//   best.json         the phase's winner: a walker file with a `report` of how it was chosen and a
//                     `provenance` with the phase's config and seed
//   population.json   the final population: [{genes, fitness}, ...]
// and the run itself: DIR/config.json (the effective config), DIR/curriculum.csv (a slope
// curriculum's steps: slope,push_max,theta_max,generations,best_steps,reached) and DIR/best.json.
// Every file is written atomically.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "evolve/run_store.hpp"

namespace pdw::io {

class RunFolder final : public evolve::RunStore {
 public:
  explicit RunFolder(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path folder(const std::string& phase) const;

  void save_config(const evolve::ExperimentConfig& config) override;
  std::optional<evolve::SavedConfig> load_config() override;
  std::string config_name() const override;
  std::optional<ga::GaState> load_checkpoint(const std::string& phase) override;
  void save_generation(const std::string& phase, const ga::GaState& state, std::optional<double> wall_seconds) override;
  void save_winner(const std::string& phase, const evolve::Winner& winner, const ga::GaState& state,
                   const evolve::ExperimentConfig& config) override;
  void save_curriculum(const std::vector<evolve::CurriculumStep>& steps) override;
  void promote_winner(const std::string& phase) override;
  std::string checkpoint_name(const std::string& phase) const override;
  std::string winner_name(const std::string& phase) const override;

  // The checkpoints of a run already in the folder: DIR/checkpoint.json and each phase's
  // DIR/P/checkpoint.json, in path order (empty: no run here).
  std::vector<std::filesystem::path> checkpoints() const;
  // Removes the files of the run in the folder (those listed above, in DIR and in each phase
  // folder that holds a checkpoint, and a phase folder left empty), so a fresh run mixes with
  // nothing of it.  Other files stay.
  void clear_run();
  // Removes what killed runs left in DIR and its phase folders (io::remove_stale_temporaries).
  void remove_stale_temporaries() const;

 private:
  std::filesystem::path dir_;
};

// How the winner was chosen, under best.json's key `report` (the key walker files have always
// had): fitness, stage, generation, robust, robustness {passed, required_steps, nominal_steps,
// variants}, candidates_checked, candidates_rejected, and when set refined, slope_curriculum_step,
// reached.
nlohmann::json winner_choice_json(const evolve::Winner& winner, const ga::GaState& state,
                                  const evolve::RobustnessSettings& settings);

}  // namespace pdw::io
