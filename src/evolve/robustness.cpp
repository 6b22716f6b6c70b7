#include "evolve/robustness.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "core/thread_pool.hpp"
#include "model/walker_genes.hpp"
#include "sim/simulation_thread.hpp"

namespace pdw::evolve {
namespace {

std::string label(const std::string& what, double v) {
  std::ostringstream s;
  s << what << v;
  return s.str();
}

}  // namespace

RobustnessCheck check_robustness(const Walker& walker, SimSettings sim, const RobustnessSettings& settings,
                                  std::size_t threads) {
  sim.max_steps = settings.required_steps;
  sim.max_time = 0;
  sim.sample_interval = 0;
  sim.scene_interval = 0;
  if (sim.stall_time <= 0) sim.stall_time = 30;  // a variant that stands still must end
  struct Job {
    std::string name;
    Walker walker;
    SimSettings sim;
  };
  std::vector<Job> jobs{{"nominal", walker, sim}};
  for (double sign : {+1.0, -1.0}) {
    Walker w = walker;
    for (const auto& gene : genome_genes(true)) gene.in(w) *= 1.0 + sign * settings.gene_tolerance;
    jobs.push_back({label("genes x", 1.0 + sign * settings.gene_tolerance), w, sim});
  }
  for (double sign : {+1.0, -1.0}) {
    Walker w = walker;
    w.slope += sign * settings.slope_tolerance;
    jobs.push_back({label("slope ", w.slope), w, sim});
  }
  SimSettings fine = sim;
  fine.dt = settings.second_dt;
  jobs.push_back({label("dt ", settings.second_dt), walker, fine});

  // Finest time step first: it is the longest job, and starting it first keeps both threads busy.
  std::vector<std::size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return jobs[a].sim.dt < jobs[b].sim.dt; });
  std::vector<SimResult> results(jobs.size());
  ThreadPool pool(threads == 0 ? 0 : std::min(threads, jobs.size()), {prepare_simulation_thread, {}});
  pool.run(order, [&](std::size_t i) { results[i] = simulate(jobs[i].walker, jobs[i].sim); });

  RobustnessCheck report;
  report.nominal_steps = results[0].steps;
  report.passed = true;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const bool passed = results[i].steps >= settings.required_steps;
    report.variants.push_back({jobs[i].name, results[i].steps, results[i].outcome, passed});
    report.passed = report.passed && passed;
  }
  return report;
}

}  // namespace pdw::evolve
