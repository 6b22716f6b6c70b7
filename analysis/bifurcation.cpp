#include "analysis/bifurcation.hpp"

#include <Eigen/Eigenvalues>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pdw::analysis {
namespace {

constexpr double complex_tolerance = 1e-10;  // |Im lambda| below this counts as real

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& j) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(j, false);
  if (solver.info() != Eigen::Success) return {};
  return {solver.eigenvalues().begin(), solver.eigenvalues().end()};
}

std::complex<double> nearest(const std::vector<std::complex<double>>& values, std::complex<double> target) {
  std::complex<double> best = values.empty() ? std::complex<double>(NAN, NAN) : values.front();
  for (auto v : values)
    if (std::abs(v - target) < std::abs(best - target)) best = v;
  return best;
}

// The complex multiplier (upper half plane) whose modulus is nearest 1.
std::complex<double> nearest_unit_pair(const std::vector<std::complex<double>>& values) {
  std::complex<double> best(NAN, NAN);
  for (auto v : values)
    if (v.imag() > complex_tolerance &&
        (std::isnan(best.real()) || std::abs(std::abs(v) - 1.0) < std::abs(std::abs(best) - 1.0)))
      best = v;
  return best;
}

// The real multiplier nearest -1 at a branch point (NaN when none is real).
double real_nearest_minus_one(const OrbitPoint& p) {
  double best = NAN;
  for (auto v : eigenvalues(p.jacobian))
    if (std::abs(v.imag()) <= complex_tolerance && (std::isnan(best) || std::abs(v.real() + 1.0) < std::abs(best + 1.0)))
      best = v.real();
  return best;
}

// Which way from a flip between branch points a and b the multiplier is past -1 (see Bifurcation).
int past_minus_one_side(const OrbitPoint& a, const OrbitPoint& b) {
  const bool a_past = real_nearest_minus_one(a) < -1.0, b_past = real_nearest_minus_one(b) < -1.0;
  if (a_past == b_past || a.slope == b.slope) return 0;
  const double towards_past = a_past ? a.slope - b.slope : b.slope - a.slope;
  return towards_past > 0.0 ? 1 : -1;
}

bool sign_change(double a, double b) { return (a < 0.0) != (b < 0.0); }

using Test = std::function<double(const TestValues&)>;

struct Trial {
  OrbitPoint point;
  Eigen::VectorXd tangent;
  double value;
};

struct LocateFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Brackets the zero of `test` between branch points a and b; trial points are corrected onto the
// branch on the hyperplane at distance sigma from a along a's tangent.
class Locator {
 public:
  Locator(const StrideMapFamily& family, const CorrectorSettings& settings, const OrbitPoint& a,
          const Eigen::VectorXd& ta, const OrbitPoint& b, const Eigen::VectorXd& tb, Test test, int& strides)
      : family_(family), settings_(settings), a_(a), ta_(ta), test_(std::move(test)), strides_(strides) {
    sigma_b_ = ta.dot(b.y() - a.y());
    // A trial point corrected further from a than twice the distance to b has left the branch
    // between them (the hyperplane crossed another branch): it locates nothing.
    reach_ = 2.0 * (b.y() - a.y()).norm();
    b_slope_ = b.slope;
    trials_[0.0] = {a, ta, test_(test_values(a, ta))};
    trials_[sigma_b_] = {b, tb, test_(test_values(b, tb))};
  }

  double sigma_b() const { return sigma_b_; }
  const Trial& at(double sigma) {
    auto it = trials_.find(sigma);
    if (it != trials_.end()) return it->second;
    const Eigen::VectorXd y_pred = a_.y() + sigma * ta_;
    CorrectorResult c = correct_orbit(family_, a_.period, y_pred, ta_, settings_);
    strides_ += c.strides;
    if (!c.ok) throw LocateFailed(c.failure);
    if (!((c.point.y() - a_.y()).norm() <= reach_)) {
      std::ostringstream why;
      why << "a trial point was corrected to slope " << c.point.slope << ", further from the bracket " << a_.slope
          << " .. " << b_slope_ << " than twice its length: it left the branch";
      throw LocateFailed(why.str());
    }
    Eigen::VectorXd t = branch_tangent(c.point, ta_);
    if (t.size() == 0) throw LocateFailed("singular bordered matrix at a trial point");
    const double value = test_(test_values(c.point, t));
    return trials_[sigma] = Trial{std::move(c.point), std::move(t), value};
  }

 private:
  const StrideMapFamily& family_;
  const CorrectorSettings& settings_;
  const OrbitPoint& a_;
  const Eigen::VectorXd& ta_;
  Test test_;
  int& strides_;
  double sigma_b_ = 0.0;
  double b_slope_ = 0.0, reach_ = 0.0;
  std::map<double, Trial> trials_;
};

Bifurcation locate(const StrideMapFamily& family, const CorrectorSettings& settings, const BranchSegment& seg,
                   std::size_t i, BifurcationKind kind, const Test& test, double slope_tolerance, int& strides) {
  Locator locator(family, settings, seg.points[i], seg.tangents[i], seg.points[i + 1], seg.tangents[i + 1], test,
                  strides);
  const double fa = locator.at(0.0).value, fb = locator.at(locator.sigma_b()).value;
  auto f = [&](double sigma) { return locator.at(sigma).value; };
  auto close_enough = [&](double lo, double hi) {
    return std::abs(locator.at(lo).point.slope - locator.at(hi).point.slope) <= slope_tolerance;
  };
  std::uintmax_t iterations = 60;
  const auto [lo, hi] = boost::math::tools::toms748_solve(f, 0.0, locator.sigma_b(), fa, fb, close_enough, iterations);
  const Trial& a = locator.at(lo);
  const Trial& b = locator.at(hi);
  const Trial& best = std::abs(a.value) <= std::abs(b.value) ? a : b;
  Bifurcation bif;
  bif.kind = kind;
  bif.point = best.point;
  bif.tangent = best.tangent;
  bif.slope = best.point.slope;
  bif.slope_bracket = std::abs(a.point.slope - b.point.slope);
  bif.after_point = static_cast<int>(i);
  const int k = best.point.period;
  bif.period_before = k;
  const auto values = eigenvalues(best.point.jacobian);
  switch (kind) {
    case BifurcationKind::flip:
      bif.period_after = 2 * k;
      bif.eigenvector = real_eigenvector(best.point.jacobian, -1.0, &bif.multiplier);
      bif.past_side = past_minus_one_side(seg.points[i], seg.points[i + 1]);
      break;
    case BifurcationKind::fold:
    case BifurcationKind::branch_point:
      bif.period_after = k;
      bif.multiplier = nearest(values, 1.0);
      break;
    case BifurcationKind::neimark_sacker:
      bif.period_after = 0;
      bif.multiplier = nearest_unit_pair(values);
      break;
  }
  return bif;
}

}  // namespace

const char* to_string(BifurcationKind kind) {
  switch (kind) {
    case BifurcationKind::flip: return "flip";
    case BifurcationKind::fold: return "fold";
    case BifurcationKind::branch_point: return "branch_point";
    case BifurcationKind::neimark_sacker: return "neimark_sacker";
  }
  return "?";
}

TestValues test_values(const OrbitPoint& point, const Eigen::VectorXd& tangent) {
  TestValues v;
  std::complex<double> plus(1.0), minus(1.0);
  for (auto lambda : eigenvalues(point.jacobian)) {
    plus *= lambda + 1.0;
    minus *= lambda - 1.0;
    if (lambda.imag() > complex_tolerance) {
      v.unit_circle *= std::norm(lambda) - 1.0;
      ++v.complex_pairs;
    }
  }
  v.flip = plus.real();
  v.multiplier_one = minus.real();
  v.slope_heading = tangent(tangent.size() - 1);
  return v;
}

Eigen::VectorXd real_eigenvector(const Eigen::MatrixXd& jacobian, double target, std::complex<double>* value) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(jacobian, true);
  if (solver.info() != Eigen::Success) return {};
  int best = -1;
  for (int i = 0; i < solver.eigenvalues().size(); ++i) {
    const auto lambda = solver.eigenvalues()(i);
    if (std::abs(lambda.imag()) > complex_tolerance) continue;
    if (best < 0 || std::abs(lambda.real() - target) < std::abs(solver.eigenvalues()(best).real() - target)) best = i;
  }
  if (best < 0) return {};
  if (value) *value = solver.eigenvalues()(best);
  Eigen::VectorXd v = solver.eigenvectors().col(best).real();
  return v.normalized();
}

BifurcationSearch find_bifurcations(const StrideMapFamily& family, const BranchSegment& seg,
                                    const CorrectorSettings& settings, double slope_tolerance) {
  BifurcationSearch search;
  for (std::size_t i = 0; i + 1 < seg.points.size(); ++i) {
    const TestValues a = test_values(seg.points[i], seg.tangents[i]);
    const TestValues b = test_values(seg.points[i + 1], seg.tangents[i + 1]);
    std::vector<std::pair<BifurcationKind, Test>> changes;
    if (sign_change(a.flip, b.flip)) changes.push_back({BifurcationKind::flip, [](const TestValues& v) { return v.flip; }});
    if (sign_change(a.slope_heading, b.slope_heading))
      changes.push_back({BifurcationKind::fold, [](const TestValues& v) { return v.slope_heading; }});
    else if (sign_change(a.multiplier_one, b.multiplier_one))
      changes.push_back({BifurcationKind::branch_point, [](const TestValues& v) { return v.multiplier_one; }});
    if (a.complex_pairs > 0 && a.complex_pairs == b.complex_pairs && sign_change(a.unit_circle, b.unit_circle))
      changes.push_back({BifurcationKind::neimark_sacker, [](const TestValues& v) { return v.unit_circle; }});
    for (const auto& [kind, test] : changes) {
      try {
        search.found.push_back(locate(family, settings, seg, i, kind, test, slope_tolerance, search.strides));
      } catch (const std::exception& e) {
        std::ostringstream why;
        why << to_string(kind) << " between slopes " << seg.points[i].slope << " and " << seg.points[i + 1].slope
            << " not located: " << e.what();
        search.failures.push_back(why.str());
      }
    }
  }
  return search;
}

}  // namespace pdw::analysis
