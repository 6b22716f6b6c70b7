#pragma once
// The one thing the analyser needs from a walking model: its stride map.  Given the Poincare
// section state just after a heel strike, simulate one step and return the section state just
// after the next heel strike.  A step can fail (the walker fell): that is an outcome, not an
// exception.  Any model plugs in: the ODE walker restarted from a section state, the reference
// simplest walker, or an analytic map in a test.
//
// Words: pdw follows Garcia et al. (1998), whose "stride function" takes the state after one heel
// strike to the state after the next.  So a *stride* here is that one step of the map P (not the
// two steps of a gait-lab stride); a *step* is the same interval seen in the walk (step periods,
// step lengths); P^k is the k-fold stride map.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace pdw::analysis {

struct StrideOutcome {
  bool ok = false;            // false: the step did not end in a heel strike (fell, timed out)
  Eigen::VectorXd next;       // section state just after the next heel strike (when ok)
  double period = 0.0;        // time from this heel strike to the next [model time units]
  // Optional, NaN when the model does not know them:
  double step_length = std::numeric_limits<double>::quiet_NaN();  // distance travelled [length]
  double energy_lost = std::numeric_limits<double>::quiet_NaN();  // mechanical energy dissipated [energy]
  std::string failure;        // why not ok, in words ("fell backward at t = 3.2")
  // d next / d section, filled only by a map that differentiates its own stride (an exact model's
  // variational equations); empty otherwise.  The fixed-point search uses it instead of finite
  // differences when given such a map (fixed_point.hpp).
  Eigen::MatrixXd jacobian;

  static StrideOutcome fell(std::string why) {
    StrideOutcome o;
    o.failure = std::move(why);
    return o;
  }
};

using StrideMap = std::function<StrideOutcome(const Eigen::VectorXd& section)>;

// The k-fold map P^k: k steps in a row; period, step length and energy are summed, and the
// Jacobians chained (J_k ... J_1) when every step has one.  Fails at the first failing step,
// saying which.
StrideOutcome iterate_stride(const StrideMap& map, const Eigen::VectorXd& section, int k);

// The section states of a period-k orbit: x and its k − 1 images (fewer when a stride fails).
std::vector<Eigen::VectorXd> orbit_points(const StrideMap& map, const Eigen::VectorXd& x, int k);

// |x − p|_inf to the nearest of `points`, so that two walks of one cycle that stop at different
// phases compare; infinity when none has x's dimension.
double distance_to_nearest(const Eigen::VectorXd& x, const std::vector<Eigen::VectorXd>& points);

}  // namespace pdw::analysis
