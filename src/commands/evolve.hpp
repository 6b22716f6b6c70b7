#pragma once
// `pdw evolve` as a function: the paper's GA over the walker's genes (evolve::run_evolution) in an
// output folder (io::RunFolder), checkpointed every generation, with its evaluations on the other
// ranks under mpirun.  evolve_into is the part `pdw run` shares.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "commands/failure.hpp"
#include "evolve/evolution_run.hpp"
#include "evolve/experiment_config.hpp"

namespace pdw::commands {

// A config key set by a front end, as typed, with the name its messages give the key: pdw's
// --population 40 is key ga.population, flag --population, text 40.
struct FieldText {
  std::string key, flag, text;
};

struct EvolveRequest {
  std::string config;                   // TOML, or a run's config.json; empty: the paper's values
  std::vector<FieldText> fields;        // put over the config's values, in order
  std::vector<std::string> start_from;  // walker files that seed the first population (replace walker.start_from)
  std::filesystem::path out = "evolve-out";
  bool resume = false;                  // continue from out/checkpoint.json
  bool force = false;                   // replace a run already in out (else a checkpoint there is refused)
};

// What an evolution says while it runs: after each generation, at the end of each phase, and what
// the user should know once (a resume with the legacy settings of a key its run predates).
struct EvolveProgress {
  std::function<void(const evolve::GenerationProgress&)> on_generation;
  std::function<void(const std::string& phase)> on_phase_end;
  std::function<void(const std::string& note)> on_note;
};

struct EvolveResult {
  evolve::ExperimentConfig config;      // as run
  evolve::EvolveOutcome outcome;
  std::filesystem::path best;           // out/best.json
  // "best walker out/best.json walks 40 steps (passed the robustness check ...)"
  std::string verdict_line() const;
};

// Failure::bad_request for a field's text its key does not accept, or a config the fields make
// invalid, naming the flag; a bad config file or start walker fails as its reader says.
EvolveResult evolve(const EvolveRequest& request, const EvolveProgress& progress = {});

// What a fresh evolution does with a run already in its folder.
enum class ExistingRun {
  refuse,   // RunInFolder when the folder holds a checkpoint
  resume,   // continue it
  replace,  // remove its files first (io::RunFolder::clear_run)
};

// Failure::bad_request when both are asked.
ExistingRun existing_run(bool resume, bool force);

// A fresh evolution asked of a folder that holds one (a checkpoint), neither resumed nor replaced.
// A bad request; src/app names its flags.
struct RunInFolder : Failure {
  explicit RunInFolder(const std::string& message) : Failure(Kind::bad_request, message) {}
};

// `config`'s evolution in folder `out`, on the MPI ranks when under mpirun, with `out` locked
// (io::FolderLock: io::FolderInUse when another pdw writes there).
evolve::EvolveOutcome evolve_into(const evolve::ExperimentConfig& config, const std::filesystem::path& out,
                                  ExistingRun existing, const EvolveProgress& progress);

}  // namespace pdw::commands
