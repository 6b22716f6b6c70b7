// Wall and CPU time of a piece of work, for the benchmarks that print their figures beside a baseline
// measured in the same process.  CPU time is the process's own, so a loaded machine inflates the wall
// figures but much less the CPU ones, which are the ones the ratios are taken from.
#pragma once

#include <chrono>
#include <ctime>

namespace pdw::bench {

struct Seconds {
  double wall = 0.0, cpu = 0.0;
};

inline double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The cost of one call of `f`.
template <class F>
Seconds timed(F&& f) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_now();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(), cpu_now() - c0};
}

// The mean cost of one call of `f`, over at least `min_seconds` of CPU.
template <class F>
Seconds per_call(F&& f, double min_seconds) {
  int calls = 0;
  Seconds total;
  while (total.cpu < min_seconds) {
    const Seconds s = timed(f);
    total.wall += s.wall;
    total.cpu += s.cpu;
    ++calls;
  }
  return {total.wall / calls, total.cpu / calls};
}

}  // namespace pdw::bench
