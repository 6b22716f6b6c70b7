#include "analysis/first_passage_chain.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <vector>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string chain_text(double v) { return significant_text(v, 4); }

using Key = std::vector<long long>;

struct Mesh {
  std::vector<Eigen::VectorXd> states;  // each cell's representative
  std::map<Key, std::size_t> index;
  std::vector<Eigen::Triplet<double>> q;
  std::vector<double> fall;             // per cell
};

Key key_of(const Eigen::VectorXd& x, const Eigen::VectorXd& origin, const Eigen::VectorXd& widths) {
  Key k(static_cast<std::size_t>(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) k[static_cast<std::size_t>(i)] = std::llround((x(i) - origin(i)) / widths(i));
  return k;
}

Mesh build(const StrideMapFamily& family, const Eigen::VectorXd& start, const std::vector<SlopeBin>& bins,
           const MarkovChainSettings& s) {
  std::vector<StrideMap> maps;
  for (const SlopeBin& b : bins) maps.push_back(family.at(b.slope));
  Mesh m;
  const auto cell = [&](const Eigen::VectorXd& x) {
    const auto [it, added] = m.index.emplace(key_of(x, start, s.cell_widths), m.states.size());
    if (added) {
      if (m.states.size() >= s.max_cells)
        throw MeshTooLarge("the Markov chain's mesh reached " + std::to_string(s.max_cells) +
                           " cells, the most allowed (max_cells), and still grows: coarsen it (wider cell_widths) or "
                           "allow more cells (estimated memory " + chain_text(memory_per_cell(static_cast<int>(start.size()), static_cast<int>(bins.size())) *
                                                                         static_cast<double>(s.max_cells) / 1e6) + " MB at the limit)");
      m.states.push_back(x);
      m.fall.push_back(0.0);
    }
    return it->second;
  };
  cell(start);
  for (std::size_t i = 0; i < m.states.size(); ++i) {
    const Eigen::VectorXd x = m.states[i];
    for (std::size_t b = 0; b < bins.size(); ++b) {
      const StrideOutcome o = maps[b](x);
      if (!o.ok || !o.next.allFinite()) m.fall[i] += bins[b].probability;
      else m.q.emplace_back(static_cast<int>(i), static_cast<int>(cell(o.next)), bins[b].probability);
    }
  }
  return m;
}

// Which cells fall for sure, sooner or later: those that cannot reach a set of cells that never
// falls (a cell that cannot reach any falling cell).  Two searches backwards along Q's graph.
std::vector<bool> falls_surely(const Eigen::SparseMatrix<double>& q, const std::vector<double>& fall) {
  const std::size_t n = fall.size();
  std::vector<std::vector<std::size_t>> into(n);  // into[j]: the cells i with Q(i, j) > 0
  for (int k = 0; k < q.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(q, k); it; ++it)
      if (it.value() > 0) into[static_cast<std::size_t>(it.col())].push_back(static_cast<std::size_t>(it.row()));
  const auto backwards = [&](std::vector<bool> seen) {
    std::deque<std::size_t> queue;
    for (std::size_t i = 0; i < n; ++i)
      if (seen[i]) queue.push_back(i);
    for (; !queue.empty(); queue.pop_front())
      for (std::size_t i : into[queue.front()])
        if (!seen[i]) seen[i] = true, queue.push_back(i);
    return seen;
  };
  std::vector<bool> falling(n);
  for (std::size_t i = 0; i < n; ++i) falling[i] = fall[i] > 0;
  const std::vector<bool> can_fall = backwards(falling);
  std::vector<bool> never(n);
  for (std::size_t i = 0; i < n; ++i) never[i] = !can_fall[i];
  std::vector<bool> may_stay = backwards(never);
  for (std::size_t i = 0; i < n; ++i) may_stay[i] = !may_stay[i];
  return may_stay;
}

}  // namespace

double memory_per_cell(int dimension, int slope_bins) {
  const double row = 16.0 * slope_bins;  // a value and an index per entry, as triplet and as CSC
  return 8.0 * dimension + 8.0 * dimension + 64.0 + row + 10.0 * row;
}

FirstPassageChain first_passage_chain(const StrideMapFamily& family, const Eigen::VectorXd& start, const RandomSlope& slope,
                                      const MarkovChainSettings& s) {
  const std::vector<SlopeBin> bins = discretise(slope, s.slope_bins, s.span);
  if (s.cell_widths.size() != start.size())
    throw std::invalid_argument("Markov chain: " + std::to_string(s.cell_widths.size()) + " cell widths for a section of dimension " +
                                std::to_string(start.size()));
  for (Eigen::Index i = 0; i < s.cell_widths.size(); ++i)
    if (!(s.cell_widths(i) > 0 && std::isfinite(s.cell_widths(i))))
      throw std::invalid_argument("Markov chain: cell width " + std::to_string(i) + " is " + chain_text(s.cell_widths(i)) + ", expected > 0");
  if (s.max_cells < 1) throw std::invalid_argument("Markov chain: max_cells 0, expected >= 1");
  const double per_cell = memory_per_cell(static_cast<int>(start.size()), s.slope_bins);
  if (per_cell * static_cast<double>(s.max_cells) > s.max_memory_mb * 1e6)
    throw MeshTooLarge("a Markov chain of up to " + std::to_string(s.max_cells) + " cells with " + std::to_string(s.slope_bins) +
                       " slope bins needs an estimated " + chain_text(per_cell * static_cast<double>(s.max_cells) / 1e6) +
                       " MB, more than the " + chain_text(s.max_memory_mb) + " MB allowed: allow fewer cells (max_cells) or fewer slope_bins");

  const Mesh m = build(family, start, bins, s);
  const auto n = static_cast<Eigen::Index>(m.states.size());
  Eigen::SparseMatrix<double> q(n, n);
  q.setFromTriplets(m.q.begin(), m.q.end());  // duplicates (two bins into one cell) are summed
  FirstPassageChain c;
  c.cells = m.states.size();
  c.transitions = static_cast<std::size_t>(q.nonZeros());
  c.memory_mb = per_cell * static_cast<double>(c.cells) / 1e6;
  c.fall_probability = m.fall[0];
  const Eigen::Map<const Eigen::VectorXd> fall(m.fall.data(), n);

  // lambda_2 by power iteration on the row vector pi (pi Q), normalised to sum 1 each time.
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(n);
  pi(0) = 1.0;
  const Eigen::SparseMatrix<double> qt = q.transpose();
  for (c.iterations = 1; c.iterations <= s.max_iterations; ++c.iterations) {
    c.escape = pi.dot(fall);
    Eigen::VectorXd next = qt * pi;
    const double mass = next.sum();
    if (!(mass > 0)) {  // everything falls in one step
      c.escape = 1.0, c.converged = true;
      break;
    }
    next /= mass;
    const double change = (next - pi).lpNorm<1>();
    pi = std::move(next);
    if (change <= s.tolerance) {
      c.escape = pi.dot(fall);
      c.converged = true;
      break;
    }
  }
  c.lambda = 1.0 - c.escape;
  c.mfpt_eigenvalue = c.escape > 0 ? 1.0 / c.escape : std::numeric_limits<double>::infinity();

  // A cell from which the walk may end in a set of cells that never falls has an infinite MFPT;
  // the others form a closed, well-posed system (I - Q) tau = 1.
  const std::vector<bool> finite = falls_surely(q, m.fall);
  c.mfpt_start = std::numeric_limits<double>::infinity();
  if (!finite[0]) return c;
  std::vector<int> sub(m.states.size(), -1);
  int size = 0;
  for (std::size_t i = 0; i < sub.size(); ++i)
    if (finite[i]) sub[i] = size++;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < size; ++i) entries.emplace_back(i, i, 1.0);
  for (const Eigen::Triplet<double>& t : m.q)  // a finite cell leads to finite cells only
    if (finite[static_cast<std::size_t>(t.row())]) entries.emplace_back(sub[static_cast<std::size_t>(t.row())], sub[static_cast<std::size_t>(t.col())], -t.value());
  Eigen::SparseMatrix<double> a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() == Eigen::Success) {
    const Eigen::VectorXd tau = lu.solve(Eigen::VectorXd::Ones(size));
    if (lu.info() == Eigen::Success && tau.allFinite() && tau(0) > 0) c.mfpt_start = tau(0);
  }
  return c;
}

}  // namespace pdw::analysis
