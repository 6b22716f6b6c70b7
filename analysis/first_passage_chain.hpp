#pragma once
// The mean first-passage time (MFPT) of a walker on a slope that varies randomly from step to step,
// as a Markov chain (Byl & Tedrake 2009): the section states the walker reaches are cut into cells
// of a grid, each cell represented by the first reached state in it; from each, one step at each
// slope bin of the discretised distribution (random_slope.hpp) leads to another cell or to the
// absorbing state "fallen".  Two numbers come out:
//   - from the chain's second-largest eigenvalue lambda_2 (the fallen state has 1): the expected
//     steps to a fall from the quasi-stationary distribution, 1 / (1 - lambda_2); 1 - lambda_2 is
//     computed as the fall probability under that distribution, so it keeps its digits when tiny;
//   - from the fundamental matrix: the expected steps to a fall from the start's cell,
//     ((I - Q)^-1 1)_start (a sparse LU solve).
// The mesh grows from the start over the cells reached; its size is bounded (MeshTooLarge).
// Plain functions on a StrideMapFamily: no walker, no model.

#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>

#include "analysis/random_slope.hpp"
#include "analysis/stride_map_family.hpp"

namespace pdw::analysis {

struct MarkovChainSettings {
  int slope_bins = 21;          // of the slope distribution
  double span = 4.0;            // the bins cover mean ± span·sigma (the tails go to the end bins)
  Eigen::VectorXd cell_widths;  // one per section coordinate, each > 0 [section units]
  std::size_t max_cells = 20000;
  double max_memory_mb = 512;   // refused up front when max_cells cells would need more (memory_per_cell)
  int max_iterations = 1000000; // of the power iteration for lambda_2
  double tolerance = 1e-13;     // its convergence, |pi_{n+1} - pi_n|_1
};

// The mesh's estimated memory per cell [bytes]: its state, its key, its row of the transition
// matrix and that row's share of the LU factors (taken as 10 times the row).
double memory_per_cell(int dimension, int slope_bins);

// The mesh reached more cells than allowed, or would need more memory than allowed.
struct MeshTooLarge : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FirstPassageChain {
  std::size_t cells = 0;         // transient states (the fallen state aside)
  std::size_t transitions = 0;   // nonzero entries of Q
  double memory_mb = 0.0;        // the estimate for the mesh as built
  double fall_probability = 0.0; // of one step from the start's cell
  double lambda = 0.0;           // lambda_2: the largest eigenvalue of Q
  double escape = 0.0;           // 1 - lambda_2
  double mfpt_eigenvalue = 0.0;  // 1 / (1 - lambda_2); +inf when the chain never falls
  double mfpt_start = 0.0;       // ((I - Q)^-1 1)_start; +inf when (I - Q) is singular (a closed set of cells)
  bool converged = false;        // the power iteration
  int iterations = 0;
};

// `start`: a section state of the gait (its fixed point).  Throws std::invalid_argument for bad
// settings (widths of the wrong dimension or not > 0, bins < 1) or a bad slope, MeshTooLarge as above.
FirstPassageChain first_passage_chain(const StrideMapFamily& family, const Eigen::VectorXd& start, const RandomSlope& slope,
                                      const MarkovChainSettings& settings);

}  // namespace pdw::analysis
