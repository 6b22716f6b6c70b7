#include "evolve/gait_walks.hpp"

#include <utility>

namespace pdw::evolve {

const char* to_string(CoordinatesBecause because) {
  switch (because) {
    case CoordinatesBecause::asked: return "asked for (full_state)";
    case CoordinatesBecause::knee_released: return "the heel strikes release the stance knee, which the section assumes resting";
    case CoordinatesBecause::knee_rests: break;
  }
  return "the stance knee rests on its stop after every heel strike";
}

SimplestGaitWalk simplest_gait_walk(const analysis::SimplestWalker& model, analysis::SimplestGait gait,
                                    double perturbation, int steps) {
  SimplestGaitWalk w;
  w.period_one_gait = analysis::simplest_walker_period_one_gait(model.slope, gait);
  const Eigen::VectorXd start =
      analysis::simplest_walker_section(w.period_one_gait(0), w.period_one_gait(1) * (1.0 + perturbation));
  w.series = analysis::simulate_simplest_walker(model, start, steps);
  w.map = analysis::simplest_walker_stride_map(model);
  return w;
}

WalkerGaitWalk ode_gait_walk(const Walker& walker, const SimSettings& sim, int steps, bool full_state) {
  WalkerGaitWalk w;
  analysis::GaitSeries full = walker_gait_series(walker, sim, steps, WalkerCoordinates::full_state);
  const bool released = heel_strikes_release_stance_knee(full, full.steps() / 2);
  w.because = full_state ? CoordinatesBecause::asked
              : released ? CoordinatesBecause::knee_released
                         : CoordinatesBecause::knee_rests;
  w.coordinates = full_state || released ? WalkerCoordinates::full_state : WalkerCoordinates::section;
  w.series = w.coordinates == WalkerCoordinates::section ? section_series(full) : std::move(full);
  w.map = walker_stride_map(walker, sim, w.coordinates);
  return w;
}

GaitWalk kneed_gait_walk(const KneedWalker& walker, int steps) {
  return {kneed_gait_series(walker, steps), kneed_section_map(walker), kneed_section_jacobian(walker)};
}

}  // namespace pdw::evolve
