#pragma once
// The basin of a walker's gait in its start: from which initial leg angle θ and push (the genes
// of section 4's start, equation 1) the walk converges onto the walker's own orbit.  The orbit is
// found once, by Newton from the walk of the walker as it is (its own θ and push); each cell of a
// θ × push grid then walks from that start and is judged by where it ends: on the orbit (within
// `tolerance` of one of its k points, section units), on another gait, or fallen.  In the exact
// model (src/kneed, no integration noise) or the ODE walker.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

enum class BasinModel { exact, ode };

// The most starts a grid may have: each is a walk and a cell kept in memory (about 64 bytes and
// a failure text), so a grid of 10000 x 10000 values (1e8 starts, 7 GB and growing) is refused
// before any walk.
inline constexpr std::size_t max_basin_starts = 1000000;

struct BasinSettings {
  BasinModel model = BasinModel::exact;
  std::vector<double> thetas, pushes;  // the grid [rad], [rad / time unit]
  int steps = 150;                     // strides walked from each start
  double tolerance = 1e-6;             // [section units] to the orbit at the walk's end
  SimSettings sim;                     // the ODE walker's (dt 0.001)
  std::size_t threads = 1;             // cells on this many threads (0 = all cores); results do not depend on it
};

enum class BasinOutcome { converged, other_gait, fell };
// Inline: src/io's basin files name the outcomes without linking the simulator's library.
inline const char* to_string(BasinOutcome outcome) {
  switch (outcome) {
    case BasinOutcome::converged: return "converged";
    case BasinOutcome::other_gait: return "other_gait";
    default: return "fell";
  }
}

struct BasinCell {
  double theta = 0.0, push = 0.0;
  BasinOutcome outcome = BasinOutcome::fell;
  int steps = 0;             // strides walked
  double distance = 0.0;     // |x_end − orbit|_inf (nearest phase); NaN when it fell
  std::string failure;       // why it fell
};

struct Basin {
  int period = 0;                      // of the walker's orbit
  std::vector<Eigen::VectorXd> orbit;  // its k section states
  double max_multiplier = 0.0;
  std::vector<BasinCell> cells;        // θ-major: cells[i * pushes.size() + j]
};

// "10000 x 10000 values give 1e+08 starts, more than the limit of 1000000: ..." (of the theta
// and push grids) when the grid has more than max_basin_starts; nothing when it has not.
std::optional<std::string> basin_grid_problem(std::size_t thetas, std::size_t pushes);

// Throws std::runtime_error when the walker as it is has no orbit to measure the basin of (it
// falls, or Newton fails from its walk), std::invalid_argument for an empty grid or one that
// basin_grid_problem refuses.
Basin measure_basin(const Walker& walker, const BasinSettings& settings);

}  // namespace pdw::evolve
