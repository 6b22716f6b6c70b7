#pragma once
// The low end of a gait's branch in the slope (the paper's future work: near-zero slopes).  From an
// orbit of P^k at one slope, down the slope by Newton at each step (each orbit the next one's
// guess), the step halved wherever the orbit is lost, until the step is below a tolerance: the
// lowest slope at which the gait exists (or, with stable_only, is still stable), to that
// tolerance.  Unlike `pdw sweep`'s continuation it needs no slope derivative (P^k at each slope
// only), so it gets as close to an end where the stride itself stops existing (the rimless wheel
// rolling back short of its next spoke) as to a smooth fold.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "analysis/settings.hpp"
#include "analysis/stride_map_family.hpp"

namespace pdw::search {

struct LowEndSettings {
  double step = 0.01;         // [rad] first step down the slope
  double tolerance = 1e-7;    // [rad] the step at which the search stops: the end's accuracy
  double floor = 0.0;         // [rad] no slope below this is tried (the end is then the floor)
  bool stable_only = false;   // an orbit counts only while it is stable (max |λ| < 1)
  analysis::AnalysisSettings analysis;  // Newton's settings
};

struct LowEnd {
  bool found = false;         // the orbit at the starting slope itself
  double slope = std::numeric_limits<double>::quiet_NaN();  // the lowest slope with the orbit
  Eigen::VectorXd orbit;      // P^k's fixed point there
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();  // there
  double cycle_length = std::numeric_limits<double>::quiet_NaN();    // of k steps there
  double cycle_energy_lost = std::numeric_limits<double>::quiet_NaN();
  bool reached_floor = false;
  double lost_at = std::numeric_limits<double>::quiet_NaN();  // the last slope tried below it (NaN at the floor)
  std::string why;            // why the orbit was lost there
  int newton_solves = 0;
};

// Throws std::invalid_argument for a period < 1, a step or tolerance <= 0, a floor above the slope.
LowEnd low_end_of_branch(const analysis::StrideMapFamily& family, double slope, const Eigen::VectorXd& guess, int period,
                         const LowEndSettings& settings = {});

}  // namespace pdw::search
