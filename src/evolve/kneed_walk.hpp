#pragma once
// The exact model (src/kneed) for the commands (experiment layer): its walk as the same SimResult
// the ODE walker's simulation gives, so `pdw simulate --model kneed` writes the same files, and
// its walk and stride maps for `pdw analyse --model kneed`.

#include "analysis/gait_series.hpp"
#include "analysis/stride_map.hpp"
#include "kneed/walk.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

struct KneedWalker {
  kneed::Mechanism mechanism;
  kneed::WalkStart start;
  kneed::Settings settings;
};

// A simulation of the exact model: outcome (a failed stride is `fell`, or `stalled` when it timed
// out, `blew_up` when its state did; the reason names the exact model's outcome), heel strikes,
// samples every settings.sample_interval, events (heel strikes, knee strikes, toe-offs).
SimResult simulate_kneed(const KneedWalker& walker, const SimSettings& settings);

// The free walk and the section stride map, plain and differentiated (exact Jacobian).
analysis::GaitSeries kneed_gait_series(const KneedWalker& walker, int steps);
analysis::StrideMap kneed_section_map(const KneedWalker& walker);
analysis::StrideMap kneed_section_jacobian(const KneedWalker& walker);

}  // namespace pdw::evolve
