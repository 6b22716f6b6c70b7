#pragma once
// The basin size of a gait: the share of a box of section states around its orbit from which the
// stride map converges onto the orbit.  The box spans the section's free directions, the range
// of dP^k at the orbit (an orthonormal basis from its SVD): a section with constraints (both feet
// on the ground, a locked knee) has fewer free directions than coordinates, and a state off them
// is no state the walker can be in after a heel strike.  Half-width w along each direction
// [section units]; `samples` states drawn uniformly in it (std::mt19937_64, deterministic by
// seed), each walked until it is within `tolerance` of an orbit point, falls, or `max_steps`
// pass.  The share comes with its Wilson score interval.  Plain functions on a stride map: no
// walker, no model (src/evolve/basin varies a gene walker's start instead).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "analysis/stride_map.hpp"

namespace pdw::analysis {

struct SectionBasinSettings {
  double half_width = 0.05;   // [section units] along each free direction
  int samples = 200;
  int max_steps = 300;
  double tolerance = 1e-6;    // [section units], |x - nearest orbit point|_inf
  std::uint64_t seed = 1;
  double confidence = 0.95;
  double rank_tolerance = 1e-9;  // singular values below this × the largest are constraint directions
};

struct SectionBasin {
  int dimension = 0;          // free directions of the box
  Eigen::MatrixXd directions; // their orthonormal basis, one column each
  int samples = 0, converged = 0, fell = 0, undecided = 0;  // undecided: neither within max_steps
  double share = 0.0, lower = 0.0, upper = 0.0;
};

// `orbit`: the k points of a period-k orbit of `map`; `jacobian`: d P^k / d x at orbit[0].
// Throws std::invalid_argument for an empty orbit, a Jacobian of the wrong size, or bad settings.
SectionBasin section_basin(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, const Eigen::MatrixXd& jacobian,
                           const SectionBasinSettings& settings);

}  // namespace pdw::analysis
