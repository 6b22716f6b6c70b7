#pragma once
// A bifurcation sweep of a stride-map family over a range of slopes, the analysis behind
// `pdw sweep`:
//   1. the period-1 orbit, found by Newton at the start slope and continued in slope both ways
//      (continuation.hpp), with its multipliers at every point;
//   2. its bifurcations (bifurcation.hpp), each located to slope_tolerance;
//   3. at each flip, the period-2k branch it gives birth to, followed the same way (branch
//      switching along the -1 eigenvector), and so on up to max_period (period 4, then 8);
//   4. the brute-force diagram (brute_force.hpp): what the free walk settles onto at each slope;
//   5. its agreement with the branches (sweep_agreement.hpp): where the walk settles onto a period
//      no stable branch has, the orbit is solved for from the walk and continued as a new branch,
//      and what stays unresolved is reported, never left for the reader to spot.
// It knows no walker and no files: a family of stride maps in, branches and numbers out.

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/bifurcation.hpp"
#include "analysis/brute_force.hpp"
#include "analysis/continuation.hpp"
#include "analysis/sweep_agreement.hpp"

namespace pdw::analysis {

struct SweepSettings {
  ContinuationSettings continuation;  // slope_min and slope_max are taken from the slopes
  double slope_tolerance = 1e-9;      // [rad] bifurcations located to this bracket
  int max_period = 8;                 // follow doubled branches up to this period
  int max_branches = 32;              // no more branches than this in all
  bool follow_branches = true;
  bool brute_force = true;
  BruteForceSettings brute;
};

// Throws std::invalid_argument naming the first bad field.
void validate(const SweepSettings& settings);

struct SweepStart {
  double slope = 0.0;           // [rad] where the period-1 orbit is first solved for
  Eigen::VectorXd orbit_guess;  // Newton's first guess there
  // The brute-force walk's first state, at slopes.front().  Empty: the walker has no walk there
  // (`walk_failure` says why, for a note), and the brute force walks the slopes from the start
  // slope up, from orbit_guess (the walker's own walk settled there).
  Eigen::VectorXd walk_start;
  std::string walk_failure;
};

struct Branch {
  int period = 1;
  std::vector<OrbitPoint> points;     // in the order of travel along the branch
  std::string origin;                 // how the branch was found, in words
  int parent = -1;                    // the branch it was born from (-1 for the period-1 branch)
  std::vector<std::string> ends;      // why it stops, at each end it was followed to
  int strides = 0;
};

struct SweepResult {
  std::vector<Branch> branches;            // the period-1 branch first
  std::vector<Bifurcation> bifurcations;   // by slope
  std::optional<BruteForceDiagram> brute_force;
  // Where the brute force walks a period no stable branch has, and whether the sweep then found
  // that orbit from the walk itself (and which branch), or why not.
  std::vector<Disagreement> disagreements;
  std::vector<std::string> notes;          // what could not be done, and why
  int strides = 0;                         // single steps simulated in all
};

// No period-1 orbit at the start slope: the sweep cannot begin.
struct NoOrbitAtStart : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `slopes` ascending (see slope_grid.hpp); the start slope must lie in [front, back].
SweepResult sweep_slopes(const StrideMapFamily& family, const std::vector<double>& slopes, const SweepStart& start,
                         const SweepSettings& settings);

// The period-1 orbit at a slope by Newton from a guess (the sweep's first point).  Throws
// NoOrbitAtStart with Newton's reason.
OrbitPoint period_one_orbit(const StrideMapFamily& family, double slope, const Eigen::VectorXd& guess,
                            const CorrectorSettings& settings, int* strides = nullptr);

}  // namespace pdw::analysis
