// The exact model's two cost targets, each printed beside its baseline measured in the same run:
//  1. one stride of the exact model (kneed_section_map) from the walker's fixed point, against one
//     stride of the ODE walker (walker_stride_map at dt 0.001) from the same section state; also
//     the exact stride with its Jacobian (variational equations).  Goal: exact >= 10x faster.
//  2. the Floquet multipliers of the walker in the exact model: Newton with the exact Jacobian from
//     0.1 % off the fixed point, then the eigenvalues; and the whole `pdw analyse --model kneed`
//     pipeline (an 80-step walk from the start + analyse_gait).  Goal: <= 0.1 s.  Baseline: the
//     same Newton search on the ODE walker at dt 0.001 with central differences (its defaults).
// Wall and CPU seconds of this process (the machine is shared; CPU is the work's own).
//   bench_kneed [WALKER.json]   (default assets/walkers/slope0.05-push.json)
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/gait_analysis.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_stride_map.hpp"
#include "io/mechanism_file.hpp"
#include "../bench_clock.hpp"

namespace {

using namespace pdw;

volatile double sink;  // keeps the strides from being optimised away

using pdw::bench::Seconds, pdw::bench::per_call;

void row(const char* what, Seconds s, const char* note = "") {
  std::printf("%-68s %11.6f %11.6f  %s\n", what, s.cpu, s.wall, note);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.05-push.json";
  const io::KneedWalkerFile file = io::load_kneed_walker_file(path);
  if (!file.genes) {
    std::fprintf(stderr, "bench_kneed: %s has no genes: the ODE baseline needs a gene walker\n", path.c_str());
    return 2;
  }
  const evolve::KneedWalker walker = io::kneed_walker(file);  // as pdw analyse --model kneed builds it
  const analysis::StrideMap exact = evolve::kneed_section_map(walker), exact_jacobian = evolve::kneed_section_jacobian(walker);
  SimSettings sim;
  sim.dt = 0.001;
  const analysis::StrideMap ode = evolve::walker_stride_map(*file.genes, sim);

  // The exact fixed point, from the exact model's own analysis of its walk.
  const analysis::AnalysisSettings exact_settings;
  const analysis::GaitAnalysis reference =
      analysis::analyse_gait(evolve::kneed_gait_series(walker, 80), &exact, exact_settings, &exact_jacobian);
  if (!reference.fixed_point || !reference.fixed_point->converged) {
    std::fprintf(stderr, "bench_kneed: %s: the exact model finds no orbit to start from\n", path.c_str());
    return 1;
  }
  const int k = reference.orbit_period;
  const Eigen::VectorXd x = reference.fixed_point->fixed_point;
  std::printf("bench_kneed: %s, orbit of %d stride(s), max |multiplier| %.4f (exact)\n", path.c_str(), k,
              reference.max_floquet_modulus);
  std::printf("%-68s %11s %11s\n", "", "CPU s", "wall s");

  const Seconds ode_stride = per_call([&] { sink = ode(x).period; }, 1.0);
  const Seconds exact_stride = per_call([&] { sink = exact(x).period; }, 1.0);
  const Seconds exact_stride_jacobian = per_call([&] { sink = exact_jacobian(x).jacobian(0, 0); }, 1.0);
  row("one ODE stride, dt 0.001 (baseline)", ode_stride);
  char note[128];
  std::snprintf(note, sizeof note, "%.1fx faster than ODE (goal >= 10x)", ode_stride.cpu / exact_stride.cpu);
  row("one exact stride", exact_stride, note);
  std::snprintf(note, sizeof note, "%.1fx faster than an ODE stride", ode_stride.cpu / exact_stride_jacobian.cpu);
  row("one exact stride with its Jacobian", exact_stride_jacobian, note);

  Eigen::VectorXd start = x;
  start *= 1.001;
  const analysis::AnalysisSettings ode_settings = evolve::walker_analysis_settings();
  int ode_strides = 0;
  const Seconds ode_floquet = per_call(
      [&] {
        const auto r = analysis::find_fixed_point(ode, start, k, ode_settings);
        sink = analysis::floquet_multipliers(r.jacobian, ode_settings).max_modulus;
        ode_strides = r.strides;
      },
      1.0);
  const Seconds exact_floquet = per_call(
      [&] {
        const auto r = analysis::find_fixed_point(exact, start, k, exact_settings, &exact_jacobian);
        sink = analysis::floquet_multipliers(r.jacobian, exact_settings).max_modulus;
      },
      1.0);
  const Seconds exact_pipeline = per_call(
      [&] {
        sink = analysis::analyse_gait(evolve::kneed_gait_series(walker, 80), &exact, exact_settings, &exact_jacobian)
                   .max_floquet_modulus;
      },
      1.0);
  std::snprintf(note, sizeof note, "%d strides", ode_strides);
  row("Floquet multipliers, ODE dt 0.001, central differences (baseline)", ode_floquet, note);
  std::snprintf(note, sizeof note, "%.1fx faster than ODE (goal <= 0.1 s)", ode_floquet.cpu / exact_floquet.cpu);
  row("Floquet multipliers, exact model, exact Jacobian", exact_floquet, note);
  std::snprintf(note, sizeof note, "%s the 0.1 s goal", exact_pipeline.cpu <= 0.1 ? "within" : "OVER");
  row("80-step exact walk + analyse_gait (pdw analyse --model kneed)", exact_pipeline, note);
  return 0;
}
