#include "evolve/basin.hpp"

#include "core/number_text.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/gait_analysis.hpp"
#include <numeric>

#include "core/thread_pool.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_stride_map.hpp"
#include "kneed/from_genes.hpp"
#include "sim/simulation_thread.hpp"

namespace pdw::evolve {
namespace {

KneedWalker exact_walker(const Walker& w) { return {kneed::mechanism_from_walker(w), {kneed::initial_state(w), false}, {}}; }

analysis::GaitSeries walk(const Walker& w, const BasinSettings& s) {
  if (s.model == BasinModel::ode) return walker_gait_series(w, s.sim, s.steps);
  return kneed_gait_series(exact_walker(w), s.steps);
}

// The walker's own orbit: Newton from its own walk.
Basin orbit_of(const Walker& walker, const BasinSettings& s) {
  analysis::GaitAnalysis g;
  analysis::StrideMap map;
  if (s.model == BasinModel::ode) {
    map = walker_stride_map(walker, s.sim);
    g = analyse_walker(walker, s.sim, s.steps);
  } else {
    const KneedWalker k = exact_walker(walker);
    map = kneed_section_map(k);
    const analysis::StrideMap jacobian = kneed_section_jacobian(k);
    g = analysis::analyse_gait(kneed_gait_series(k, s.steps), &map, analysis::AnalysisSettings{}, &jacobian);
  }
  if (g.series.fell)
    throw std::runtime_error("the walker falls from its own start after " + std::to_string(g.series.steps()) +
                             " steps (" + g.series.failure + "): no orbit to measure the basin of");
  if (!g.fixed_point || !g.fixed_point->converged)
    throw std::runtime_error("no orbit found from the walker's own walk" +
                             (g.fixed_point ? " (" + g.fixed_point->failure + ")" : std::string(" (not periodic)")));
  Basin b;
  b.period = g.orbit_period;
  b.max_multiplier = g.multipliers ? g.multipliers->max_modulus : std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd x = g.fixed_point->fixed_point;
  for (int i = 0; i < b.period; ++i) {
    b.orbit.push_back(x);
    const analysis::StrideOutcome next = map(x);
    if (!next.ok) throw std::runtime_error("the orbit's stride " + std::to_string(i + 1) + " fails: " + next.failure);
    x = next.next;
  }
  return b;
}

BasinCell cell(const Walker& walker, const Basin& basin, const BasinSettings& s, double theta, double push) {
  BasinCell c{theta, push, BasinOutcome::fell, 0, std::numeric_limits<double>::quiet_NaN(), ""};
  Walker w = walker;
  w.genes.theta = theta;
  w.options.initial_push = push;
  analysis::GaitSeries series;
  try {
    series = walk(w, s);
  } catch (const std::invalid_argument& e) {  // a start the exact model cannot take
    c.failure = e.what();
    return c;
  }
  c.steps = series.steps();
  if (series.fell || series.sections.empty()) {
    c.failure = series.failure;
    return c;
  }
  c.distance = analysis::distance_to_nearest(series.sections.back(), basin.orbit);
  c.outcome = c.distance <= s.tolerance ? BasinOutcome::converged : BasinOutcome::other_gait;
  return c;
}

}  // namespace

std::optional<std::string> basin_grid_problem(std::size_t thetas, std::size_t pushes) {
  const double starts = double(thetas) * double(pushes);
  if (starts <= double(max_basin_starts)) return std::nullopt;
  return std::to_string(thetas) + " x " + std::to_string(pushes) + " values give " + significant_text(starts, 6) +
         " starts, more than the limit of " + std::to_string(max_basin_starts) + ": use a larger STEP or a shorter range";
}

Basin measure_basin(const Walker& walker, const BasinSettings& s) {
  if (s.thetas.empty() || s.pushes.empty()) throw std::invalid_argument("basin: the theta and push grids must not be empty");
  if (const auto problem = basin_grid_problem(s.thetas.size(), s.pushes.size())) throw std::invalid_argument("basin: theta x push: " + *problem);
  if (s.steps < 1) throw std::invalid_argument("basin: steps = " + std::to_string(s.steps) + ", expected >= 1");
  if (s.model == BasinModel::ode) prepare_simulation_thread();
  Basin b = orbit_of(walker, s);
  const std::size_t n = s.thetas.size() * s.pushes.size();
  b.cells.resize(n);
  ThreadPool pool(s.threads, {[] { prepare_simulation_thread(); }, {}});
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  pool.run(order, [&](std::size_t i) {
    b.cells[i] = cell(walker, b, s, s.thetas[i / s.pushes.size()], s.pushes[i % s.pushes.size()]);
  });
  return b;
}

}  // namespace pdw::evolve
