#include "app/evolve_into.hpp"

#include <iomanip>
#include <memory>
#include <sstream>

#include "app/terminal.hpp"
#include "evolve/walker_metrics.hpp"
#include "io/run_folder.hpp"
#include "mpi/walker/mpi_launch.hpp"

namespace pdw::app {
namespace {

std::string progress_line(const evolve::GenerationProgress& p) {
  const auto& h = p.state.history.back();
  std::ostringstream s;
  s << std::setprecision(4) << (p.phase.empty() ? "" : p.phase + " ") << "gen " << p.state.generation << "/"
    << p.generations << "  stage " << h.stage_name << "  best " << h.best << "  mean " << h.mean << "  best steps "
    << evolve::best_steps(p.state) << "  " << std::setprecision(3)
    << p.evaluations_per_second << " evals/s  ETA " << static_cast<int>(p.eta_seconds) << " s";
  return s.str();
}

}  // namespace

evolve::EvolveOutcome evolve_into(const evolve::ExperimentConfig& config, const std::filesystem::path& out, bool resume) {
  evolve::RunOptions options;
  options.evaluator = mpi::mpi_evaluators(config.ga.population, out);  // empty unless under mpirun
  io::RunFolder folder(out);
  auto progress = std::make_shared<Progress>();
  options.resume = resume;
  options.on_generation = [progress](const evolve::GenerationProgress& p) { progress->update(progress_line(p)); };
  options.on_phase_end = [progress](const std::string&) { progress->done(); };
  return evolve::run_evolution(config, folder, options);
}

}  // namespace pdw::app
