#include "commands/evolve.hpp"

#include "commands/failure.hpp"
#include "evolve/experiment_fields.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/folder_lock.hpp"
#include "io/output_schema.hpp"
#include "io/run_folder.hpp"
#include "io/walker_file.hpp"
#include "mpi/walker/mpi_launch.hpp"

namespace pdw::commands {

ExistingRun existing_run(bool resume, bool force) {
  if (resume && force) bad_request("resume and force: a run is either continued or replaced, not both");
  return resume ? ExistingRun::resume : force ? ExistingRun::replace : ExistingRun::refuse;
}

evolve::EvolveOutcome evolve_into(const evolve::ExperimentConfig& config, const std::filesystem::path& out,
                                  ExistingRun existing, const EvolveProgress& progress) {
  evolve::RunOptions options;
  // Before the lock creates the folder: a job refused for its rank count leaves nothing behind.
  options.evaluator = mpi::mpi_evaluators(config.ga.population, out);  // empty unless under mpirun
  const io::FolderLock lock(out);
  io::RunFolder folder(out);
  folder.remove_stale_temporaries();  // what killed runs left
  if (existing != ExistingRun::resume) {
    const auto checkpoints = folder.checkpoints();
    if (!checkpoints.empty() && existing == ExistingRun::refuse)
      throw RunInFolder("'" + out.string() + "' holds an evolution run (" + checkpoints.front().string() +
                        "): a fresh run would overwrite it; resume it, or replace it");
    folder.clear_run();
  }
  options.resume = existing == ExistingRun::resume;
  options.on_generation = progress.on_generation;
  options.on_phase_end = progress.on_phase_end;
  options.on_note = progress.on_note;
  return evolve::run_evolution(config, folder, options);
}

EvolveResult evolve(const EvolveRequest& r, const EvolveProgress& progress) {
  const ExistingRun existing = existing_run(r.resume, r.force);
  EvolveResult result;
  evolve::ExperimentConfig& c = result.config = r.config.empty() ? evolve::paper_config() : io::load_experiment_config(r.config);
  try {
    for (const auto& f : r.fields) evolve::set_from_flag(c, f.key, f.flag, f.text);
    evolve::validate(c);
  } catch (const evolve::SettingError& e) {
    bad_request(e.what());
  }
  if (!r.start_from.empty()) {
    c.start_from.clear();
    for (const std::filesystem::path path : r.start_from) {
      const auto file = std::filesystem::absolute(path).lexically_normal();
      try {
        c.start_from.push_back({file, io::load_walker_file(file).walker});
      } catch (const io::NotAGeneWalker& e) {
        bad_request("pdw evolve: " + field("start_from") + " " + path.string() + ": " + io::not_evolvable(e));
      }
    }
  }
  result.outcome = evolve_into(c, r.out, existing, progress);
  result.best = r.out / io::schema::file::best_json;
  return result;
}

std::string EvolveResult::verdict_line() const {
  const evolve::EvolveOutcome& r = outcome;
  return "best walker " + best.string() + " walks " + std::to_string(r.best_steps) + " steps" +
         (r.robust ? " (passed the robustness check" : " (did NOT pass the robustness check") +
         (config.certify.required ? (r.robust ? " and is certified" : " and the certificate") : "") +
         (r.certificate ? "; " + r.certificate->verdict_line() : std::string()) + ")";
}

}  // namespace pdw::commands
