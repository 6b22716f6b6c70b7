// How good are multipliers estimated from data?  On walks of pdw's own models, whose multipliers
// are known exactly (the simplest walker's stride map at slope 0.009, the compass gait in the exact
// model), walked with process noise (added to the section state before each stride) and
// measurement noise (added to the recorded sections), analysed as users' data are
// (analysis::analyse_sections, no model): the error of the largest modulus against the exact one,
// how often the 95 % bootstrap interval holds it, how often the bias warning is raised, and the
// noise past which the estimate is no better than a guess (a uniform guess in [0, 1] has a mean
// absolute error of (m^2 + (1 - m)^2) / 2 for a true modulus m).  A plain program printing tables
// (docs/results/data_estimates.md has its output):
//   bench_data_estimates [REPEATS (default 20)] [--example FILE]
// --example writes 300 sections of the simplest walker with process noise 1e-4 as a CSV (the
// examples/consumer data file) and exits.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "analysis/data_analysis.hpp"
#include "analysis/gait_analysis.hpp"
#include "analysis/simplest_walker.hpp"
#include "evolve/gait_walks.hpp"
#include "io/mechanism_file.hpp"

namespace {

using namespace pdw;
using namespace pdw::analysis;

struct Model {
  std::string name;
  StrideMap map;
  Eigen::VectorXd fixed_point;
  std::vector<std::string> coordinates;
  std::vector<int> free;  // the coordinates noise is added to and recorded
  double max_modulus = 0.0;
};

Model exact(std::string name, StrideMap map, const Eigen::VectorXd& start, std::vector<std::string> coordinates,
            std::vector<int> free, const AnalysisSettings& settings) {
  const auto walk = iterate_stride_map(map, start, 30, coordinates);
  const auto a = analyse_gait(walk, &map, settings);
  if (!a.fixed_point || !a.fixed_point->converged || !a.multipliers || !a.multipliers->ok) {
    std::fprintf(stderr, "%s: no fixed point\n", name.c_str());
    std::exit(1);
  }
  return {std::move(name), std::move(map), a.fixed_point->fixed_point, std::move(coordinates), std::move(free),
          a.multipliers->max_modulus};
}

Model simplest() {
  const SimplestWalker model{.slope = 0.009};
  auto walk = evolve::simplest_gait_walk(model, SimplestGait::long_period, 0.0, 1);
  return exact("simplest walker, slope 0.009", walk.map, walk.period_one_gait, walk.series.coordinates, {0, 1, 2, 3}, {});
}

Model compass() {
  const auto file = io::load_kneed_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/compass-gait.json");
  auto walk = evolve::kneed_gait_walk(io::kneed_walker(file), 1);
  // The knee is locked (its coordinates stay 0): noise and records on the thighs only.
  return exact("compass gait (exact model)", walk.map, walk.series.sections.front(), walk.series.coordinates, {0, 1, 3, 4}, {});
}

// A noisy walk's recorded sections, or an empty series if the walker fell.
GaitSeries noisy_walk(const Model& m, int sections, double process, double measurement, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  GaitSeries s;
  for (int i : m.free) s.coordinates.push_back(m.coordinates[i]);
  Eigen::VectorXd x = m.fixed_point;
  for (int n = 0; n < sections; ++n) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(m.free.size()));
    for (std::size_t i = 0; i < m.free.size(); ++i) y(static_cast<Eigen::Index>(i)) = x(m.free[i]) + measurement * unit(rng);
    s.sections.push_back(y);
    s.heel_strike_times.push_back(n);
    if (n > 0) s.step_periods.push_back(1.0);
    if (n + 1 == sections) break;
    Eigen::VectorXd pushed = x;
    for (int i : m.free) pushed(i) += process * unit(rng);
    const auto step = m.map(pushed);
    if (!step.ok) return {};
    x = step.next;
  }
  s.step_lengths.assign(s.step_periods.size(), NAN);
  s.energy_lost.assign(s.step_periods.size(), NAN);
  return s;
}

void table(const Model& m, bool with_measurement, int repeats) {
  const double guess = (m.max_modulus * m.max_modulus + (1 - m.max_modulus) * (1 - m.max_modulus)) / 2;
  std::printf("\n%s: exact max |lambda| %.6f; noise: process%s; %d walks a cell; a uniform guess errs by %.3f\n\n",
              m.name.c_str(), m.max_modulus, with_measurement ? " = measurement" : " only", repeats, guess);
  std::printf("| noise | strides | analysed | period 1 | bias (mean error) | mean abs error | inside 95 %% interval | warned |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (double noise : {1e-4, 3e-4, 1e-3, 3e-3, 1e-2}) {
    for (int strides : {50, 100, 200, 500, 1000}) {
      int analysed = 0, period_one = 0, inside = 0, warned = 0, fell = 0;
      double bias = 0, abs_error = 0;
      for (int r = 0; r < repeats; ++r) {
        const auto walk = noisy_walk(m, strides + 1, noise, with_measurement ? noise : 0.0, 1000 * strides + r);
        if (walk.sections.empty()) {
          ++fell;
          continue;
        }
        const auto d = analyse_sections(walk);
        if (d.gait.period == 1) ++period_one;
        if (!d.multipliers.estimate.ok) continue;
        ++analysed;
        const double e = d.multipliers.estimate.max_modulus - m.max_modulus;
        bias += e;
        abs_error += std::abs(e);
        inside += d.multipliers.max_modulus_low <= m.max_modulus && m.max_modulus <= d.multipliers.max_modulus_high;
        warned += !d.multipliers.bias_warning.empty();
      }
      std::printf("| %.0e | %d | %d/%d%s | %d | ", noise, strides, analysed, repeats,
                  fell ? (" (" + std::to_string(fell) + " fell)").c_str() : "", period_one);
      if (analysed == 0) {
        std::printf("- | - | - | - |\n");
        continue;
      }
      std::printf("%+.3f | %.3f%s | %d %% | %d %% |\n", bias / analysed, abs_error / analysed,
                  abs_error / analysed >= guess ? " (guess)" : "", 100 * inside / analysed, 100 * warned / analysed);
    }
  }
}

void write_example(const char* file) {
  const Model m = simplest();
  const auto walk = noisy_walk(m, 300, 1e-4, 0.0, 7);
  std::ofstream out(file);
  out << "# 300 Poincare sections of the simplest walker (slope 0.009) walked with process noise 1e-4\n"
         "# (tests/bench/analysis/data_estimates_bench.cpp --example); exact max |lambda| "
      << m.max_modulus << "\ntime";
  for (const auto& c : walk.coordinates) out << "," << c;
  out << "\n";
  out.precision(17);
  for (std::size_t n = 0; n < walk.sections.size(); ++n) {
    out << walk.heel_strike_times[n];
    for (Eigen::Index i = 0; i < walk.sections[n].size(); ++i) out << "," << walk.sections[n](i);
    out << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--example") == 0) {
    write_example(argv[2]);
    return 0;
  }
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 20;
  for (const Model& m : {simplest(), compass()}) {
    table(m, false, repeats);
    table(m, true, repeats);
  }
}
