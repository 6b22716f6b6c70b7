#include "analysis/sweep_agreement.hpp"

#include <algorithm>

#include "analysis/sweep.hpp"

namespace pdw::analysis {
namespace {

bool any_stable_branch(const std::vector<Branch>& branches, int period, double slope) {
  return std::any_of(branches.begin(), branches.end(),
                     [&](const Branch& b) { return b.period == period && stable_at(b, slope); });
}

}  // namespace

bool stable_at(const Branch& b, double slope) {
  const auto& p = b.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool stable = p[i].multipliers.ok && p[i].multipliers.stable;
    if (p[i].slope == slope && stable) return true;
    if (i + 1 == p.size()) break;
    const double lo = std::min(p[i].slope, p[i + 1].slope), hi = std::max(p[i].slope, p[i + 1].slope);
    const bool next_stable = p[i + 1].multipliers.ok && p[i + 1].multipliers.stable;
    if (slope > lo && slope < hi && (stable || next_stable)) return true;
  }
  return false;
}

std::vector<Disagreement> find_disagreements(const std::vector<Branch>& branches, const BruteForceDiagram& diagram,
                                             int max_period) {
  std::vector<Disagreement> out;
  bool open = false;  // the last sample disagreed and `out.back()` is its stretch
  for (const AttractorSample& a : diagram.samples) {
    const bool disagrees = a.period >= 1 && a.period <= max_period && !any_stable_branch(branches, a.period, a.slope);
    if (!disagrees) {
      open = false;
      continue;
    }
    if (open && out.back().period == a.period) {
      out.back().to = a.slope;
      ++out.back().samples;
      continue;
    }
    out.push_back({a.slope, a.slope, a.period, 1, -1, {}});
    open = true;
  }
  return out;
}

bool covered(const std::vector<Branch>& branches, const BruteForceDiagram& diagram, const Disagreement& d) {
  return std::all_of(diagram.samples.begin(), diagram.samples.end(), [&](const AttractorSample& a) {
    return a.slope < d.from || a.slope > d.to || a.period != d.period || any_stable_branch(branches, d.period, a.slope);
  });
}

}  // namespace pdw::analysis
