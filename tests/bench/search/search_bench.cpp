// The frontier search's evaluation (search::frontier_value: the ladder of slopes, each a walk
// from the start in the exact model and Newton with its exact Jacobian) against the GA's
// evaluation of the same genomes in ODE (evolve::WalkerProblem::evaluate, the quick config's
// stage: equation 2 on a walk of up to 100 steps or 500 time units at dt 0.005; and the stability
// fitness, `walker.fitness = "stability"`, which the from-rest curricula evolve with), in one
// process.  The genomes: a seed walker and 9 points uniform within ±5 % of each gene's range of
// it, as a seeded start's first population (docs/frontier.md).  Also one slope's verdict
// (search::gait_at_slope) against one ODE walk of the same strides at the GA's dt and at the
// certificate's, the unit both are made of.
//   bench_search [WALKER.json]   (default assets/walkers/evolved-stability-rest-slope0.12.json)
#include <cstdio>
#include <random>
#include <string>

#include "evolve/walker_problem.hpp"
#include "evolve/walker_stride_map.hpp"
#include "io/walker_file.hpp"
#include "sim/simulate.hpp"
#include "search/frontier_search.hpp"
#include "../bench_clock.hpp"

namespace {

using namespace pdw;
using pdw::bench::Seconds, pdw::bench::per_call;

volatile double sink;

void row(const char* what, Seconds per_eval, int n, const char* note = "") {
  std::printf("%-72s %10.5f %10.5f %9.2f  %s\n", what, per_eval.cpu / n, per_eval.wall / n, n / per_eval.cpu, note);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(PDW_SOURCE_ROOT) + "/assets/walkers/evolved-stability-rest-slope0.12.json";
  const Walker seed = io::load_walker_file(path).walker;
  search::SearchSettings s;  // the search's defaults: from rest, θ up to 0.6, the ladder 0.08 .. 0.30
  const search::GeneBox box = search::gene_box(s);
  std::vector<std::vector<double>> genomes{search::genome_of(seed, s)};
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  while (genomes.size() < 10) {
    std::vector<double> x = genomes[0];
    for (std::size_t j = 0; j < x.size(); ++j)
      x[j] = std::clamp(x[j] + 0.05 * (box.upper[j] - box.lower[j]) * unit(rng), box.lower[j], box.upper[j]);
    genomes.push_back(x);
  }
  const int n = static_cast<int>(genomes.size());

  evolve::WalkerProblemSettings ga;
  ga.slope = seed.slope;
  ga.gravity = seed.gravity;
  ga.theta_max = s.theta_max;
  ga.sim.dt = 0.005;
  ga.stages = {evolve::StageSimulation{.max_time = 500.0, .max_steps = 100, .weights = {}}};
  const evolve::WalkerProblem paper(ga);
  ga.fitness = evolve::FitnessMode::stability;
  const evolve::WalkerProblem stability(ga);
  paper.prepare_thread();

  std::printf("bench_search: %s and 9 genomes within 5 %% of it (slope %.4g for the GA)\n", path.c_str(), seed.slope);
  std::printf("%-72s %10s %10s %9s\n", "", "CPU s/eval", "wall s", "evals/s");
  const Seconds ga_paper = per_call([&] { for (const auto& x : genomes) sink = paper.evaluate(x, {}).fitness; }, 2.0);
  const Seconds ga_stability = per_call([&] { for (const auto& x : genomes) sink = stability.evaluate(x, {}).fitness; }, 2.0);
  int reached = 0;
  const Seconds search_eval = per_call(
      [&] {
        reached = 0;
        for (const auto& x : genomes) {
          const auto v = search::frontier_value(search::walker_of(x, s), s.objective);
          sink = v.score;
          reached += v.reached ? 1 : 0;
        }
      },
      2.0);
  row("GA evaluation in ODE, equation 2 (quick.toml's stage, dt 0.005) (baseline)", ga_paper, n);
  row("GA evaluation, stability fitness (ODE 100 steps + exact model)", ga_stability, n);
  char note[160];
  std::snprintf(note, sizeof note, "%.1fx the equation-2 GA's rate, %.1fx the stability GA's; %d of %d reach a slope",
                ga_paper.cpu / search_eval.cpu, ga_stability.cpu / search_eval.cpu, reached, n);
  row("search evaluation in the exact model (frontier_value, the whole ladder)", search_eval, n, note);

  // The unit: one slope's verdict (a 60-stride walk + Newton) against 60 ODE strides at the GA's dt.
  search::GaitCheckSettings g;
  SimSettings sim;
  sim.dt = 0.005;
  const Seconds exact_slope = per_call([&] { sink = search::gait_at_slope(seed, seed.slope, g).max_multiplier; }, 2.0);
  const Seconds ode_walk = per_call([&] { sink = evolve::walker_gait_series(seed, sim, g.walk_steps).steps(); }, 2.0);
  sim.dt = 0.001;  // the certificate's dt (docs/certify.md)
  const Seconds ode_walk_fine = per_call([&] { sink = evolve::walker_gait_series(seed, sim, g.walk_steps).steps(); }, 2.0);
  row("ODE walk of 60 strides at dt 0.005, the GA's (baseline)", ode_walk, 1);
  row("ODE walk of 60 strides at dt 0.001, the certificate's", ode_walk_fine, 1);
  std::snprintf(note, sizeof note, "%.1fx the dt-0.005 ODE walk's rate, %.1fx the dt-0.001 one's", ode_walk.cpu / exact_slope.cpu,
                ode_walk_fine.cpu / exact_slope.cpu);
  row("one slope's verdict in the exact model (60-stride walk + Newton, exact J)", exact_slope, 1, note);
  return 0;
}
