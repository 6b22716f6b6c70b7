// The cost targets of `pdw analyse --data / --trajectory`, printed (not timed tests):
//  1. 10^5 sections of a 3-D linear map with process noise 1e-3 through analyse_sections (noise
//     floor, period, transient, return map, least squares, 500 bootstrap resamples).  Target <= 2 s.
//     Baseline: the least-squares fit alone with no bootstrap.
//  2. Rosenstein's exponent on 10^5 samples of the Lorenz system (dt 0.01), the state as it is and
//     x alone delay-embedded (mutual information, false neighbours).  Target <= 10 s on one core.
// CPU seconds of this process (single-threaded), and wall seconds (the machine is shared).
//   bench_data
#include <array>
#include <cstdio>
#include <random>

#include "analysis/data_analysis.hpp"
#include "analysis/lyapunov.hpp"
#include "../bench_clock.hpp"

namespace {

using namespace pdw::analysis;

GaitSeries linear_walk(int sections) {
  Eigen::Matrix3d j;
  j << 0.5, 0.2, 0.0, -0.3, 0.4, 0.1, 0.0, 0.1, -0.2;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> w(0.0, 1e-3);
  GaitSeries s;
  s.coordinates = {"a", "b", "c"};
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int n = 0; n < sections; ++n) {
    s.sections.push_back(x);
    s.heel_strike_times.push_back(n);
    if (n > 0) s.step_periods.push_back(1.0);
    x = j * x + Eigen::Vector3d(w(rng), w(rng), w(rng));
  }
  s.step_lengths.assign(s.step_periods.size(), NAN);
  s.energy_lost.assign(s.step_periods.size(), NAN);
  return s;
}

std::vector<std::vector<double>> lorenz(int n, double dt) {
  std::array<double, 3> v{1.0, 1.0, 1.0};
  auto f = [](const std::array<double, 3>& q) {
    return std::array<double, 3>{10 * (q[1] - q[0]), q[0] * (28 - q[2]) - q[1], q[0] * q[1] - 8.0 / 3.0 * q[2]};
  };
  auto add = [](std::array<double, 3> a, const std::array<double, 3>& b, double c) {
    for (int k = 0; k < 3; ++k) a[k] += c * b[k];
    return a;
  };
  std::vector<std::vector<double>> out(3);
  const double h = dt / 10;
  for (int i = 0; i < n + 5000; ++i) {
    for (int s = 0; s < 10; ++s) {
      const auto k1 = f(v), k2 = f(add(v, k1, h / 2)), k3 = f(add(v, k2, h / 2)), k4 = f(add(v, k3, h));
      for (int k = 0; k < 3; ++k) v[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
    }
    if (i >= 5000)
      for (int k = 0; k < 3; ++k) out[k].push_back(v[k]);
  }
  return out;
}

}  // namespace

int main() {
  using pdw::bench::timed;
  const auto walk = linear_walk(100000);
  DataAnalysis d;
  const auto all = timed([&] { d = analyse_sections(walk); });
  StationaryFitSettings plain;
  plain.bootstrap_samples = 0;
  const auto fit = timed([&] { fit_stationary_multipliers(walk.sections, 0, 1, plain); });
  std::printf("10^5 sections, analyse_sections (500 bootstrap resamples): %.2f s CPU, %.2f s wall (target <= 2 s); "
              "period %d, max |lambda| %.4f [%.4f, %.4f]\n",
              all.cpu, all.wall, d.gait.period, d.multipliers.estimate.max_modulus, d.multipliers.max_modulus_low,
              d.multipliers.max_modulus_high);
  std::printf("  baseline: the least-squares fit alone, no bootstrap: %.3f s CPU\n", fit.cpu);
  const auto series = lorenz(100000, 0.01);
  LyapunovEstimate state, embedded;
  const auto t_state = timed([&] { state = largest_lyapunov_exponent(series, 0.01); });
  const auto t_embedded = timed([&] { embedded = largest_lyapunov_exponent({series[0]}, 0.01); });
  std::printf("Rosenstein, 10^5 Lorenz samples, the 3-D state: %.2f s CPU, %.2f s wall (target <= 10 s); exponent %.4f "
              "(published 0.906), Theiler window %d, divergence followed %zu samples\n",
              t_state.cpu, t_state.wall, state.exponent, state.theiler_window, state.divergence.size() - 1);
  std::printf("Rosenstein, 10^5 Lorenz samples, x delay-embedded (AMI + FNN): %.2f s CPU, %.2f s wall; exponent %.4f, "
              "dimension %d, delay %d\n",
              t_embedded.cpu, t_embedded.wall, embedded.exponent, embedded.dimension, embedded.delay);
}
