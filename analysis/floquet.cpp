#include "analysis/floquet.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::MatrixXd& a, std::string& failure) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) {
    failure = solver.info() == Eigen::NoConvergence ? "Eigen::EigenSolver did not converge"
                                                    : "Eigen::EigenSolver failed";
    return {};
  }
  std::vector<std::complex<double>> values(solver.eigenvalues().begin(), solver.eigenvalues().end());
  // Largest modulus first; ties (conjugate pairs) by imaginary part, positive first.
  std::sort(values.begin(), values.end(), [](auto a, auto b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    return a.imag() > b.imag();
  });
  return values;
}

}  // namespace

int FloquetMultipliers::pinned_count() const {
  return static_cast<int>(std::count(pinned.begin(), pinned.end(), true));
}

FloquetMultipliers floquet_multipliers(const Eigen::MatrixXd& jacobian,
                                       const AnalysisSettings& settings) {
  FloquetMultipliers m;
  if (jacobian.rows() == 0 || jacobian.rows() != jacobian.cols() || !jacobian.allFinite()) {
    m.failure = "Jacobian is empty, not square or not finite";
    return m;
  }
  m.values = sorted_eigenvalues(jacobian, m.failure);
  if (m.values.empty()) return m;
  m.ok = true;
  for (auto v : m.values) {
    const bool pinned = std::abs(v) < settings.constraint_multiplier_tolerance;
    m.pinned.push_back(pinned);
    if (!pinned) m.max_modulus = std::max(m.max_modulus, std::abs(v));
  }
  m.stable = m.max_modulus < 1.0;
  return m;
}

MultiplierEstimate estimate_multipliers(const std::vector<Eigen::VectorXd>& sections, int period,
                                        const Eigen::VectorXd& reference, double noise_floor,
                                        const AnalysisSettings& settings) {
  MultiplierEstimate e;
  if (period < 1 || sections.empty()) {
    e.failure = "no period to fit";
    return e;
  }
  const double rounding = 1e-15 * std::max(1.0, reference.lpNorm<Eigen::Infinity>());
  const double floor = settings.lsq_noise_factor * std::max(noise_floor, rounding);
  // The phase of the series that ends at the last state, which is the phase of `reference`.
  const int last = static_cast<int>(sections.size()) - 1;
  std::vector<Eigen::VectorXd> delta;
  for (int n = last % period; n <= last; n += period) delta.push_back(sections[n] - reference);
  // The latest consecutive pairs where both deviations are above the floor.
  std::vector<int> use;
  for (int m = static_cast<int>(delta.size()) - 2; m >= 0 && static_cast<int>(use.size()) < settings.lsq_max_pairs; --m)
    if (delta[m].lpNorm<Eigen::Infinity>() > floor && delta[m + 1].lpNorm<Eigen::Infinity>() > floor)
      use.push_back(m);
  const auto dim = reference.size();
  const auto count = static_cast<Eigen::Index>(use.size());
  Eigen::MatrixXd d0(dim, count), d1(dim, count);
  Eigen::RowVectorXd weight(count);
  for (Eigen::Index c = 0; c < count; ++c) {
    weight(c) = 1.0 / delta[use[c]].norm();
    d0.col(c) = weight(c) * delta[use[c]];
    d1.col(c) = weight(c) * delta[use[c] + 1];
  }
  e.samples = static_cast<int>(count);
  if (e.samples < 2) {
    e.failure = "fewer than 2 transient steps above the noise floor (" + significant_text(floor, 3) + ")";
    return e;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(d0, Eigen::ComputeThinU);
  const auto& sigma = svd.singularValues();
  int rank = 0;
  while (rank < sigma.size() && sigma(rank) > settings.lsq_rank_tolerance * sigma(0)) ++rank;
  if (rank == 0) {  // every deviation is 0 (an EigenSolver of a 0 x 0 matrix would crash)
    e.failure = "the transient's deviations are all 0";
    return e;
  }
  if (e.samples < rank + 2) {
    e.failure = std::to_string(e.samples) + " transient steps above the noise floor for a " +
                std::to_string(rank) + "-dimensional fit";
    return e;
  }
  e.rank = rank;
  const Eigen::MatrixXd u = svd.matrixU().leftCols(rank);
  // [A b] [y0; w] = y1 in the least-squares sense (the weighted constant row carries b).
  Eigen::MatrixXd z(rank + 1, count);
  z.topRows(rank) = u.transpose() * d0;
  z.row(rank) = weight;
  const Eigen::MatrixXd y1 = u.transpose() * d1;
  const Eigen::MatrixXd ab_t = z.transpose().colPivHouseholderQr().solve(y1.transpose());
  const Eigen::MatrixXd at = ab_t.topRows(rank);
  e.values = sorted_eigenvalues(at.transpose(), e.failure);
  if (e.values.empty()) return e;
  e.ok = true;
  for (auto v : e.values) e.max_modulus = std::max(e.max_modulus, std::abs(v));
  return e;
}

}  // namespace pdw::analysis
