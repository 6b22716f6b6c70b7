#pragma once
// Whether a sweep's branches agree with its own brute force.  The free walk settling onto a
// period-p gait at a slope is a fact about that slope: a stable period-p orbit exists there.  A
// sweep whose branches show none (for p up to the periods it follows) contradicts itself, and
// must say so rather than print both.  The sweep (sweep.hpp) then looks for the orbit from the
// walk itself and records here whether that resolved it, and how, or why not.

#include <string>
#include <vector>

#include "analysis/brute_force.hpp"

namespace pdw::analysis {

struct Branch;

// Some stretch of the branch covers `slope` (a point on it, or two consecutive points either side
// of it) and is stable there (at least one of those points is: a bifurcation between them leaves
// the side the slope is on unsaid, and the free walk near a bifurcation has not settled anyway).
bool stable_at(const Branch& branch, double slope);

// Consecutive brute-force slopes where the walk has the same period p and no branch of period p
// is stable.
struct Disagreement {
  double from = 0.0, to = 0.0;  // [rad] the first and last such slope
  int period = 0;
  int samples = 0;              // brute-force slopes in [from, to]
  int resolved_by = -1;         // the branch found afterwards that covers them all (-1: none)
  std::string detail;           // how it was resolved, or why it was not, in words
  bool resolved() const { return resolved_by >= 0; }
};

// The disagreements between `branches` and `diagram`, by slope; periods above `max_period` are
// not followed by the branches and are left out.
std::vector<Disagreement> find_disagreements(const std::vector<Branch>& branches, const BruteForceDiagram& diagram,
                                             int max_period);

// Every slope of `d` is covered by a stable branch of its period among `branches`.
bool covered(const std::vector<Branch>& branches, const BruteForceDiagram& diagram, const Disagreement& d);

}  // namespace pdw::analysis
