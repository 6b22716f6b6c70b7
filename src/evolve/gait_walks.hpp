#pragma once
// The walks `pdw analyse` analyses, each with the stride map its analysis differentiates: the
// simplest walking model started off its period-1 gait, the ODE walker on the section or on the
// full planar state, and the exact model (kneed) with its exact Jacobian.

#include <optional>

#include <Eigen/Dense>

#include "analysis/gait_series.hpp"
#include "analysis/simplest_walker.hpp"
#include "analysis/stride_map.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walker_stride_map.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

struct GaitWalk {
  analysis::GaitSeries series;
  analysis::StrideMap map;
  std::optional<analysis::StrideMap> exact;  // the same map returning its exact Jacobian
};

// `steps` steps of the simplest model from its period-1 `gait`, θ' scaled by 1 + perturbation (on
// the section) so that the walk shows a transient.
struct SimplestGaitWalk : GaitWalk {
  Eigen::VectorXd period_one_gait;  // the gait started near
};
SimplestGaitWalk simplest_gait_walk(const analysis::SimplestWalker& model, analysis::SimplestGait gait,
                                    double perturbation, int steps);

// The section's stance knee rests on its stop; a walk whose heel strikes (in its second half)
// leave that knee opening is analysed on the full planar state, whose map is the walk's own.
enum class CoordinatesBecause { asked, knee_released, knee_rests };
struct WalkerGaitWalk : GaitWalk {
  WalkerCoordinates coordinates = WalkerCoordinates::section;
  CoordinatesBecause because = CoordinatesBecause::knee_rests;
};
// Why the walk has its coordinates, for gait.json: "asked for (full_state)", "the heel strikes
// release the stance knee, ...", "the stance knee rests on its stop after every heel strike".
const char* to_string(CoordinatesBecause because);
WalkerGaitWalk ode_gait_walk(const Walker& walker, const SimSettings& sim, int steps, bool full_state);

GaitWalk kneed_gait_walk(const KneedWalker& walker, int steps);

}  // namespace pdw::evolve
