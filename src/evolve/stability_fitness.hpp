#pragma once
// Beyond the paper: a genome scored by its gait's stability instead of the distance it walks
// (walker.fitness = "stability").  In the exact planar model (src/kneed, exact Jacobians, no
// integration noise): the walk from the walker's own start (equation 1's, from rest or pushed),
// the period-1 orbit Newton finds from that walk's last section (the period-2 orbit when there is
// no period-1 one), its largest free Floquet multiplier, and how far up the slope the orbit's
// branch stays stable (continued in steps of margin_step).  The score rises with each:
//   steps / walk_steps                             in [0, 1]   walks from its start
//   + 1                                            an orbit was found
//   + 2 · max(0, 1 − max|λ|)                       in [0, 2]   the orbit is stable, the more the better
//   + stable slope margin / (margin_step · margin_steps)   in [0, 1]   only while stable at the slope
// so a walker that walks but has no orbit scores below one with an unstable orbit, which scores
// below any stable one.

#include <limits>
#include <string>

#include "model/walker.hpp"

namespace pdw::evolve {

struct StabilitySettings {
  int walk_steps = 40;        // the exact model's walk from the start
  double margin_step = 0.01;  // [rad] slope step of the branch continuation
  int margin_steps = 4;       // steps looked at up the slope (the margin is capped at their sum)
};

struct StabilityScore {
  int steps = 0;               // strides of the walk from the start
  double time = 0.0;           // its duration [time units]
  double distance = 0.0;       // summed step lengths
  int period = 0;              // of the orbit found (1 or 2), 0 = none
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();
  double stable_margin = 0.0;  // [rad] up the slope the branch stays stable (0 when unstable at the slope)
  double fitness = 0.0;
  std::string failure;         // why the walk ended early or no orbit was found ("" otherwise)
};

StabilityScore stability_score(const Walker& walker, const StabilitySettings& settings = {});

}  // namespace pdw::evolve
