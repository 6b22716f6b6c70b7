#include "analysis/stationary_multipliers.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

// Eigenvalues largest modulus first, none pinned (an estimate has no section constraints).
std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& a, std::string& failure) {
  AnalysisSettings none;
  none.constraint_multiplier_tolerance = 0.0;
  const FloquetMultipliers m = floquet_multipliers(a, none);
  if (!m.ok) failure = m.failure;
  return m.values;
}

// [A b] from the normal equations of z(m+1) = A z(m) + b over the pairs, each counted `weight[m]`
// times (the bootstrap's resampling); false if singular.
bool solve_fit(const Eigen::MatrixXd& z0, const Eigen::MatrixXd& z1, const std::vector<int>& weight,
               Eigen::MatrixXd& a, Eigen::VectorXd& b) {
  const auto r = z0.rows();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(r + 1, r + 1), h = Eigen::MatrixXd::Zero(r, r + 1);
  Eigen::VectorXd w(r + 1);
  for (Eigen::Index m = 0; m < z0.cols(); ++m) {
    const int count = weight.empty() ? 1 : weight[m];
    if (count == 0) continue;
    w.head(r) = z0.col(m);
    w(r) = 1.0;
    g.selfadjointView<Eigen::Lower>().rankUpdate(w, count);
    h.noalias() += static_cast<double>(count) * z1.col(m) * w.transpose();
  }
  const Eigen::MatrixXd full = g.selfadjointView<Eigen::Lower>();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(full);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
      ldlt.vectorD().minCoeff() <= 1e-14 * ldlt.vectorD().maxCoeff())
    return false;
  const Eigen::MatrixXd ab = ldlt.solve(h.transpose()).transpose();
  a = ab.leftCols(r);
  b = ab.col(r);
  return a.allFinite() && b.allFinite();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double at = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double max_modulus(const std::vector<std::complex<double>>& values) {
  double m = 0.0;
  for (auto v : values) m = std::max(m, std::abs(v));
  return m;
}

double rms_max(const Eigen::MatrixXd& columns) {  // RMS over columns, the largest row's
  if (columns.cols() == 0) return 0.0;
  return std::sqrt((columns.array().square().rowwise().sum() / static_cast<double>(columns.cols())).maxCoeff());
}

// The lag-2 instrumental estimate from the centred deviations of one phase, over the triples
// m = 0 .. n-3 each counted weight[m] times (empty: once): z(m+1) = A z(m) + e(m) gives
// C(2) = A C(1), with the measurement noise out of both.
std::vector<std::complex<double>> instrumental(const Eigen::MatrixXd& z, const std::vector<int>& weight = {}) {
  const auto n = z.cols();
  if (n < 3) return {};
  Eigen::MatrixXd c1 = Eigen::MatrixXd::Zero(z.rows(), z.rows()), c2 = c1;
  for (Eigen::Index m = 0; m + 2 < n; ++m) {
    const double w = weight.empty() ? 1.0 : weight[m];
    if (w == 0) continue;
    c1.noalias() += w * z.col(m + 1) * z.col(m).transpose();
    c2.noalias() += w * z.col(m + 2) * z.col(m).transpose();
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(c1.transpose());
  if (!lu.isInvertible()) return {};
  const Eigen::MatrixXd j = lu.solve(c2.transpose()).transpose();
  std::string failure;
  return j.allFinite() ? eigenvalues(j, failure) : std::vector<std::complex<double>>{};
}

}  // namespace

StationaryMultipliers fit_stationary_multipliers(const std::vector<Eigen::VectorXd>& sections, int first,
                                                 int period, const StationaryFitSettings& settings) {
  StationaryMultipliers f;
  f.period = std::max(period, 1);
  f.first = std::max(first, 0);
  f.confidence = settings.confidence;
  auto& e = f.estimate;
  if (sections.empty()) {
    e.failure = "no sections";
    return f;
  }
  const auto dim = sections.front().size();
  f.pairs_needed = settings.pairs_per_dimension * static_cast<int>(dim);
  std::vector<int> phase;
  for (int n = f.first; n < static_cast<int>(sections.size()); n += f.period) phase.push_back(n);
  const int pairs = static_cast<int>(phase.size()) - 1;
  e.samples = std::max(pairs, 0);
  if (pairs < f.pairs_needed) {
    e.failure = std::to_string(std::max(pairs, 0)) + " stride pairs after the transient (of " +
                std::to_string(sections.size()) + " sections, period " + std::to_string(f.period) + ", from section " +
                std::to_string(f.first) + "); the least-squares fit of a " + std::to_string(dim) +
                "-coordinate map needs at least " + std::to_string(f.pairs_needed) + " (" +
                std::to_string(settings.pairs_per_dimension) + " per coordinate), i.e. " +
                std::to_string(f.first + f.period * f.pairs_needed + 1) + " sections";
    return f;
  }
  // Centre on the mean and reduce to the subspace the deviations span.
  Eigen::MatrixXd x(dim, static_cast<Eigen::Index>(phase.size()));
  for (std::size_t i = 0; i < phase.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = sections[phase[i]];
  const Eigen::VectorXd mean = x.rowwise().mean();
  const Eigen::MatrixXd centred = x.colwise() - mean;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
  const auto& sigma = svd.singularValues();
  int rank = 0;
  while (rank < sigma.size() && sigma(rank) > settings.rank_tolerance * sigma(0)) ++rank;
  if (rank == 0) {
    e.failure = "the sections do not vary (every deviation from their mean is 0)";
    return f;
  }
  e.rank = rank;
  const Eigen::MatrixXd u = svd.matrixU().leftCols(rank);
  const Eigen::MatrixXd z = u.transpose() * centred;
  const Eigen::MatrixXd z0 = z.leftCols(pairs), z1 = z.rightCols(pairs);
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  if (!solve_fit(z0, z1, {}, a, b)) {
    e.failure = "the least-squares normal equations are singular";
    return f;
  }
  e.values = eigenvalues(a, e.failure);
  if (e.values.empty()) return f;
  e.ok = true;
  e.max_modulus = max_modulus(e.values);
  f.jacobian = u * a * u.transpose();
  const Eigen::MatrixXd i_minus_a = Eigen::MatrixXd::Identity(rank, rank) - a;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(i_minus_a);
  f.fixed_point = lu.isInvertible() ? Eigen::VectorXd(mean + u * lu.solve(b)) : mean;
  const Eigen::VectorXd z_star = u.transpose() * (f.fixed_point - mean);
  f.deviation_scale = rms_max(u * (z0.colwise() - z_star));
  f.residual_scale = rms_max(u * ((z1 - a * z0).colwise() - b));

  // Bootstrap over stride pairs.
  std::mt19937_64 rng(settings.seed);
  std::uniform_int_distribution<int> pick(0, pairs - 1);
  std::vector<std::vector<double>> moduli(e.values.size());
  std::vector<double> max_moduli, instrumental_moduli;
  std::vector<int> weight(static_cast<std::size_t>(pairs));
  for (int s = 0; s < settings.bootstrap_samples; ++s) {
    std::fill(weight.begin(), weight.end(), 0);
    for (int m = 0; m < pairs; ++m) ++weight[pick(rng)];
    Eigen::MatrixXd ab;
    Eigen::VectorXd bb;
    if (!solve_fit(z0, z1, weight, ab, bb)) continue;
    std::string failure;
    const auto values = eigenvalues(ab, failure);
    if (values.size() != e.values.size()) continue;
    for (std::size_t i = 0; i < values.size(); ++i) moduli[i].push_back(std::abs(values[i]));
    max_moduli.push_back(max_modulus(values));
    if (const auto iv = instrumental(z, weight); !iv.empty()) instrumental_moduli.push_back(max_modulus(iv));
  }
  f.bootstrap_samples = static_cast<int>(max_moduli.size());
  const double tail = (1.0 - settings.confidence) / 2.0;
  for (const auto& m : moduli) {
    f.modulus_low.push_back(percentile(m, tail));
    f.modulus_high.push_back(percentile(m, 1.0 - tail));
  }
  f.max_modulus_low = percentile(max_moduli, tail);
  f.max_modulus_high = percentile(max_moduli, 1.0 - tail);

  f.instrumental_values = instrumental(z);
  f.instrumental_max_modulus = max_modulus(f.instrumental_values);
  f.instrumental_low = percentile(instrumental_moduli, tail);
  f.instrumental_high = percentile(instrumental_moduli, 1.0 - tail);
  std::vector<std::string> warnings;
  // The two estimates disagree when their intervals do not overlap.
  if (!f.instrumental_values.empty() && !instrumental_moduli.empty() &&
      (f.instrumental_low > f.max_modulus_high || f.instrumental_high < f.max_modulus_low))
    warnings.push_back("the lag-2 instrumental estimate, unbiased under white measurement noise, gives max |lambda| = " +
                       significant_text(f.instrumental_max_modulus, 4) + " [" + significant_text(f.instrumental_low, 4) + ", " +
                       significant_text(f.instrumental_high, 4) + "], apart from the least-squares interval [" +
                       significant_text(f.max_modulus_low, 4) + ", " + significant_text(f.max_modulus_high, 4) +
                       "]: measurement noise (which pulls least squares toward 0, Ahn & Hogan 2015) or a map nonlinear at the "
                       "scale of the deviations makes the estimate unreliable");
  for (const auto& w : warnings) f.bias_warning.append(f.bias_warning.empty() ? "" : "; ").append(w);
  return f;
}

}  // namespace pdw::analysis
