#pragma once
// Cross-validation of the ODE walker against the exact model of the same walker (src/kneed): for a
// gene walker, its first step from section 4's start, one stride from the same section state, and
// its limit cycle, in both models, with the ODE walker at several time steps.  Differences are
// relative (a time over the exact time, a section state's max-norm difference over the exact
// state's max-norm), and the order of convergence in dt between consecutive time steps is
// log(d_i / d_i+1) / log(dt_i / dt_i+1).  Plain values; src/io writes them (crosscheck_files.hpp).
//
// The limit cycle is the exact model's: found from its free walk (period 1..max_period), then the
// ODE walker's orbit of the same period by Newton on its k-fold stride map started at the exact
// fixed point, so both sides describe the same orbit even where the ODE walker's own free walk
// settles on another one (its multipliers then say why).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "analysis/settings.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

constexpr double crosscheck_nan = std::numeric_limits<double>::quiet_NaN();

struct CrosscheckSettings {
  std::vector<double> dts{0.001, 0.0005, 0.00025};  // the ODE walker's time steps, largest first
  SimSettings sim;                                   // the ODE walker's other settings (dt is replaced)
  int exact_steps = 200;                             // the exact model's free walk that finds its orbit
  analysis::AnalysisSettings exact_analysis;         // its period detection and Newton
  analysis::AnalysisSettings ode_analysis;           // Newton on the ODE walker's map (its defaults:
                                                     // walker_analysis_settings())
};

// Throws std::invalid_argument naming a bad setting: no time step, a time step that is not a
// finite number > 0, the same time step twice.
void validate(const CrosscheckSettings& settings);
// The settings with the ODE walker's analysis defaults.
CrosscheckSettings default_crosscheck_settings();

// One step that ended in a heel strike: how long it took and the section state after it.
struct Landing {
  bool ok = false;
  std::string failure;  // when not ok
  double period = crosscheck_nan;
  Eigen::VectorXd section;
};

// A periodic orbit on the section.
struct Cycle {
  bool found = false;
  std::string failure;              // when not found
  int period = 0;                   // strides per cycle
  Eigen::VectorXd fixed_point;      // the section state the cycle starts from
  std::vector<double> step_periods; // of each stride of the cycle, from fixed_point
  double max_multiplier = crosscheck_nan;  // largest |λ| of the free multipliers
};

// Relative differences of the ODE walker's figures from the exact model's (NaN where either is missing).
struct Difference {
  double period = crosscheck_nan;   // |T_ode − T_exact| / T_exact (for a cycle: the largest over its strides)
  double section = crosscheck_nan;  // |x_ode − x_exact|_inf / |x_exact|_inf
};

struct OdeCrosscheck {
  double dt = 0.0;
  Landing first_step, stride;
  Cycle cycle;
  Difference first_step_difference, stride_difference, cycle_difference;
};

// Orders of convergence in dt between consecutive time steps (dts.size() − 1 each; NaN where a
// difference is missing or zero).
struct ConvergenceOrders {
  std::vector<double> first_step_period, first_step_section, stride_period, stride_section, cycle_period, cycle_section;
};

struct WalkerCrosscheck {
  std::vector<std::string> coordinates;  // of the section states
  Landing exact_first_step;              // from section 4's start, both feet on the ground
  Eigen::VectorXd stride_start;          // the exact fixed point, or the exact first step's section
  Landing exact_stride;                  // one exact stride from stride_start
  Cycle exact_cycle;
  std::vector<OdeCrosscheck> ode;        // one per time step, in the order of settings.dts
  ConvergenceOrders orders;
};

// Throws std::invalid_argument for bad settings or a walker the exact model cannot represent
// (the message names what).  Failures of a model on the way (a fall, no orbit, Newton not
// converging) are outcomes in the result.
WalkerCrosscheck crosscheck_walker(const Walker& walker, const CrosscheckSettings& settings);

// Relative differences and orders as defined above (exposed for tests).
Difference relative_difference(const Landing& ode, const Landing& exact);
double convergence_order(double dt_coarse, double difference_coarse, double dt_fine, double difference_fine);

}  // namespace pdw::evolve
