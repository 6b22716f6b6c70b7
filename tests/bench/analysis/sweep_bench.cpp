// The two cost targets of `pdw sweep`, each printed beside baselines measured in the same run:
//  1. the simplest walking model over 0.009..0.0195, step 5e-5 (211 slopes): the period-1, 2, 4
//     and 8 branches with their flips, and the brute-force diagram (250 + 48 steps per slope), as
//     `pdw sweep --model simplest --slopes 0.009:0.0195:0.00005` computes them.  Target <= 20 s.
//     Baselines: one stride; the brute force alone.
//  2. a kneed walker in the exact model over 0.05..0.30, step 0.0025 (101 slopes), exact
//     Jacobians, as `pdw sweep WALKER.json --model kneed --slopes 0.05:0.30:0.0025`.  Target <= 60 s.
//     Baselines: one plain and one differentiated stride; the period-1 branch over 0.05..0.10 with
//     exact Jacobians against the same branch with central differences (what the exact Jacobian saves).
// Wall and CPU seconds of this process (the machine is shared; CPU is the sweep's own work).
//   bench_sweep [WALKER.json]   (default assets/walkers/slope0.05-push.json)
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "analysis/simplest_walker.hpp"
#include "analysis/sweep.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walker_sweep.hpp"
#include "io/mechanism_file.hpp"
#include "../bench_clock.hpp"

namespace {

using namespace pdw::analysis;

volatile double sink;  // keeps the baselines' strides from being optimised away

using pdw::bench::Seconds, pdw::bench::per_call, pdw::bench::timed;

std::vector<double> grid(double a, double step, int n) {
  std::vector<double> s;
  for (int i = 0; i <= n; ++i) s.push_back(a + step * i);
  return s;
}

int count_points(const SweepResult& r) {
  int n = 0;
  for (const auto& b : r.branches) n += static_cast<int>(b.points.size());
  return n;
}

void header() {
  std::printf("  %-46s %9s %9s %9s %11s %9s\n", "", "wall s", "CPU s", "strides", "CPU/stride", "x base");
}

void row(const char* what, Seconds s, long strides, double baseline_cpu) {
  const double per = strides > 0 ? s.cpu / static_cast<double>(strides) : s.cpu;
  std::printf("  %-46s %9.3f %9.3f %9ld %9.1f us %9.2f\n", what, s.wall, s.cpu, strides, 1e6 * per,
              baseline_cpu > 0 ? per / baseline_cpu : 1.0);
}

void goal(const char* what, Seconds s, double target) {
  std::printf("  %s: %.1f s wall, %.1f s CPU against the target %.0f s: %.2f of it (wall), %s\n", what, s.wall, s.cpu,
              target, s.wall / target, s.wall <= target ? "met" : "MISSED");
}

void simplest() {
  std::printf("simplest walking model, slopes 0.009..0.0195 step 5e-5 (211)\n");
  SweepSettings s;  // as pdw sweep --model simplest sets them
  s.continuation.max_slope_step = 5e-5;
  s.continuation.corrector.analysis.newton_tolerance = 1e-11;
  s.continuation.corrector.analysis.finite_difference_step = 1e-6;
  s.continuation.corrector.slope_difference_step = 1e-6;
  s.brute.analysis.periodicity_tolerance = 1e-8;
  s.brute.transient_steps = 250;
  s.brute.kept_steps = 48;
  SweepStart st;
  st.slope = 0.009;
  st.orbit_guess = simplest_walker_period_one_gait(0.009, SimplestGait::long_period);
  st.walk_start = st.orbit_guess;
  const auto slopes = grid(0.009, 5e-5, 210);

  const SimplestWalker model{.slope = 0.015};
  const auto x = simplest_walker_period_one_gait(0.015, SimplestGait::long_period);
  const Seconds one = per_call([&] { sink = simplest_walker_stride(model, x).period; }, 0.2);
  SweepResult brute, full;
  SweepSettings brute_only = s;
  brute_only.follow_branches = false;
  const Seconds b = timed([&] { brute = sweep_slopes(simplest_walker_family(), slopes, st, brute_only); });
  const Seconds f = timed([&] { full = sweep_slopes(simplest_walker_family(), slopes, st, s); });
  header();
  row("baseline: one stride (at 0.015)", one, 1, one.cpu);
  row("baseline: brute force alone (211 x 298 steps)", b, brute.strides, one.cpu);
  row("the sweep: branches, flips, brute force", f, full.strides, one.cpu);
  std::printf("  the sweep: %zu branches, %d points, %zu bifurcations; %.2f x the brute force alone (CPU)\n",
              full.branches.size(), count_points(full), full.bifurcations.size(), f.cpu / b.cpu);
  goal("the sweep", f, 20.0);
}

void kneed(const std::string& file) {
  const pdw::io::KneedWalkerFile w = pdw::io::load_kneed_walker_file(file);
  const pdw::evolve::KneedWalker walker = pdw::io::kneed_walker(w);  // as pdw sweep --model kneed builds it
  std::printf("\nexact model (kneed) of %s, slopes 0.05..0.30 step 0.0025 (101), exact Jacobians\n", file.c_str());
  SweepSettings s;  // as pdw sweep WALKER.json --model kneed sets them
  s.continuation.max_slope_step = 0.0025;
  s.continuation.corrector.analysis.newton_tolerance = 1e-10;
  s.continuation.corrector.slope_difference_step = 1e-6;
  s.brute.analysis.periodicity_tolerance = 1e-8;
  s.brute.transient_steps = 200;
  s.brute.kept_steps = 48;
  const StrideMapFamily exact = pdw::evolve::kneed_stride_map_family(walker);
  const auto slopes = grid(0.05, 0.0025, 100);
  SweepStart st;
  const Seconds start = timed([&] { st = pdw::evolve::kneed_sweep_start(walker, 0.05, 0.05, 100); });

  const StrideMap plain = exact.at(0.05), differentiated = exact.differentiated(0.05);
  const Seconds one = per_call([&] { sink = plain(st.orbit_guess).period; }, 0.3);
  const Seconds one_d = per_call([&] { sink = differentiated(st.orbit_guess).period; }, 0.3);

  // The period-1 branch over 0.05..0.10 (below the first flip), exact against differences.
  SweepSettings branch = s;
  branch.brute_force = false;
  StrideMapFamily differenced = exact;
  differenced.differentiated = nullptr;
  SweepSettings fd = branch;
  fd.continuation.corrector.analysis.finite_difference_step = 1e-6;
  const auto low = grid(0.05, 0.0025, 20);
  SweepResult be, bf, full;
  const Seconds te = timed([&] { be = sweep_slopes(exact, low, st, branch); });
  const Seconds tf = timed([&] { bf = sweep_slopes(differenced, low, st, fd); });
  const Seconds t = timed([&] { full = sweep_slopes(exact, slopes, st, s); });
  header();
  row("baseline: one stride (at 0.05)", one, 1, one.cpu);
  row("baseline: one differentiated stride", one_d, 1, one.cpu);
  row("the start: 2 free walks of 100 steps", start, 200, one.cpu);
  row("period-1 branch 0.05..0.10, exact Jacobian", te, be.strides, one.cpu);
  row("the same, central differences (h 1e-6)", tf, bf.strides, one.cpu);
  row("the sweep: branches, flips, brute force", t, full.strides, one.cpu);
  std::printf("  branch 0.05..0.10: %d points exact, %d with differences; exact is %.2f x faster (CPU)\n",
              count_points(be), count_points(bf), tf.cpu / te.cpu);
  std::printf("  the sweep: %zu branches, %d points, %zu bifurcations", full.branches.size(), count_points(full),
              full.bifurcations.size());
  for (const auto& f : full.bifurcations) std::printf(" %s %.10f", to_string(f.kind), f.slope);
  std::printf("; the free walk %s\n",
              full.brute_force && full.brute_force->fell_at
                  ? ("falls at " + std::to_string(*full.brute_force->fell_at)).c_str()
                  : "walks every slope");
  goal("the sweep", {t.wall + start.wall, t.cpu + start.cpu}, 60.0);
}

}  // namespace

int main(int argc, char** argv) {
  simplest();
  kneed(argc > 1 ? argv[1] : PDW_SOURCE_ROOT "/assets/walkers/slope0.05-push.json");
  return 0;
}
