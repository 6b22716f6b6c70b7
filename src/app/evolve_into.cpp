#include "app/evolve_into.hpp"

#include <memory>

#include "app/terminal.hpp"
#include "io/run_folder.hpp"
#include "mpi/walker/mpi_launch.hpp"

namespace pdw::app {

evolve::EvolveOutcome evolve_into(const evolve::ExperimentConfig& config, const std::filesystem::path& out, bool resume) {
  evolve::RunOptions options;
  options.evaluator = mpi::mpi_evaluators(config.ga.population, out);  // empty unless under mpirun
  io::RunFolder folder(out);
  auto progress = std::make_shared<Progress>();
  options.resume = resume;
  options.on_generation = [progress](const evolve::GenerationProgress& p) { progress->update(p.line()); };
  options.on_phase_end = [progress](const std::string&) { progress->done(); };
  return evolve::run_evolution(config, folder, options);
}

}  // namespace pdw::app
