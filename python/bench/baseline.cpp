// The C++ side of python/bench/bench_pdw.py: the calls the benchmark makes from Python, made from
// C++ on the same library, best of `repeats` runs each, printed as JSON:
//   pdw_python_bench_baseline EXACT_WALKER.json ODE_WALKER.json
//   {"stride_map_1000": seconds for 1000 stride-map calls from the walker's start,
//    "simulate_300": seconds for a 300-step simulation with its trajectory kept (commands::simulate)}
#include <chrono>
#include <iostream>
#include <limits>

#include "commands/simulate.hpp"
#include "models/registry.hpp"

namespace {

template <class F>
double best_of(int repeats, F&& f) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: pdw_python_bench_baseline EXACT_WALKER.json ODE_WALKER.json\n";
    return 2;
  }
  const auto exact = pdw::models::open_walker_file(argv[1]);
  const pdw::analysis::StrideMap map = exact->stride_map();
  const Eigen::VectorXd x = *exact->start();
  double sink = 0;
  const double strides = best_of(5, [&] {
    for (int i = 0; i < 1000; ++i) sink += map(x).next[0];
  });
  const auto ode = pdw::models::open_walker_file(argv[2]);
  pdw::commands::SimulateRequest r;
  r.sim.max_steps = 300;
  r.keep_trajectory = true;
  std::size_t rows = 0;
  const double simulate = best_of(3, [&] { rows += pdw::commands::simulate(*ode, r, argv[2]).walk.rows.size(); });
  std::cout << "{\"stride_map_1000\": " << strides << ", \"simulate_300\": " << simulate << ", \"sink\": " << sink + rows << "}\n";
}
