#pragma once
// Bifurcations of a branch of period-k orbits, found between consecutive branch points by test
// functions that change sign there, and located by bracketing on the branch itself (TOMS 748 on
// the pseudo-arclength parameter, each trial point corrected onto the branch):
//   flip            a real multiplier through -1: det(J + I) changes sign; a period-2k orbit is born
//   fold            the branch turns back in slope: the tangent's slope component changes sign
//                   (and det(J - I) with it: a multiplier through +1)
//   branch_point    det(J - I) changes sign but the branch goes on in the same direction
//                   (another branch of period-k orbits crosses this one)
//   neimark_sacker  a complex pair through the unit circle: prod over pairs (|lambda|^2 - 1)
//                   changes sign with the same number of pairs on both sides
// J is d P^k / d x.  Multipliers pinned at 0 by the section change none of these signs.

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "analysis/continuation.hpp"
#include "analysis/orbit_corrector.hpp"

namespace pdw::analysis {

enum class BifurcationKind { flip, fold, branch_point, neimark_sacker };
const char* to_string(BifurcationKind kind);  // "flip", "fold", "branch_point", "neimark_sacker"

struct Bifurcation {
  BifurcationKind kind = BifurcationKind::flip;
  double slope = 0.0;                 // [rad] where the test function vanishes
  double slope_bracket = 0.0;         // [rad] width of the last bracket around `slope`
  int period_before = 1;              // k
  int period_after = 1;               // flip: 2k; fold, branch point: k; Neimark-Sacker: 0 (no period)
  std::complex<double> multiplier;    // the crossing multiplier at the located point
  Eigen::VectorXd eigenvector;        // flip: its real eigenvector (unit), the new branch's direction
  // flip: the side on which the crossing multiplier is past -1 (outside the unit circle): +1 at
  // higher slopes, -1 at lower, 0 when the branch points either side do not say (the sign of
  // d lambda / d gamma along the branch).  A supercritical flip's period-2k orbit lies there.
  int past_side = 0;
  OrbitPoint point;                   // the orbit at the located point
  Eigen::VectorXd tangent;            // the branch tangent there
  int branch = -1;                    // index of the branch it lies on (set by the sweep)
  int after_point = 0;                // lies between that branch's points after_point and after_point + 1
};

// The test functions at a branch point with its tangent.
struct TestValues {
  double flip = 0.0;          // det(J + I)
  double multiplier_one = 0.0;  // det(J - I)
  double slope_heading = 0.0;   // the tangent's slope component
  double unit_circle = 0.0;   // prod over complex pairs (|lambda|^2 - 1); 1 when there is none
  int complex_pairs = 0;
};
TestValues test_values(const OrbitPoint& point, const Eigen::VectorXd& tangent);

struct BifurcationSearch {
  std::vector<Bifurcation> found;     // in branch order
  std::vector<std::string> failures;  // a sign change that could not be located, and why
  int strides = 0;
};

// Every sign change between consecutive points of `segment`, located until the slope bracket is
// at most `slope_tolerance` (or the search gives up after 60 trial points, with the bracket so far).
BifurcationSearch find_bifurcations(const StrideMapFamily& family, const BranchSegment& segment,
                                    const CorrectorSettings& settings, double slope_tolerance);

// The real unit eigenvector of J for its real eigenvalue nearest `target` (empty if none is real).
Eigen::VectorXd real_eigenvector(const Eigen::MatrixXd& jacobian, double target, std::complex<double>* value);

}  // namespace pdw::analysis
