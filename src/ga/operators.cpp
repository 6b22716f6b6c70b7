#include "ga/operators.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace pdw::ga {

std::size_t tournament(std::span<const double> fitness, double win_probability, Rng& rng,
                       std::array<std::size_t, 2>* contestants) {
  const std::size_t n = fitness.size();
  assert(n >= 2);
  const std::size_t i = rng.below(n);
  std::size_t j = rng.below(n - 1);
  if (j >= i) ++j;
  if (contestants) *contestants = {i, j};
  const std::size_t lo = std::min(i, j), hi = std::max(i, j);
  const std::size_t winner = fitness[hi] > fitness[lo] ? hi : lo;
  const std::size_t loser = winner == lo ? hi : lo;
  return rng.bernoulli(win_probability) ? winner : loser;
}

std::vector<std::size_t> crossover(std::vector<double>& a, std::vector<double>& b, std::size_t points, Rng& rng) {
  assert(a.size() == b.size());
  const std::size_t d = a.size();
  if (d < 2) return {};
  // Partial Fisher-Yates over the gaps 1..d-1: `points` distinct cuts, each gap equally likely.
  std::vector<std::size_t> gaps(d - 1);
  std::iota(gaps.begin(), gaps.end(), std::size_t{1});
  const std::size_t k = std::min(points, gaps.size());
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t r = i + static_cast<std::size_t>(rng.below(gaps.size() - i));
    std::swap(gaps[i], gaps[r]);
  }
  gaps.resize(k);
  std::sort(gaps.begin(), gaps.end());
  bool swapping = false;
  std::size_t next = 0;
  for (std::size_t g = 0; g < d; ++g) {
    while (next < gaps.size() && gaps[next] == g) {
      swapping = !swapping;
      ++next;
    }
    if (swapping) std::swap(a[g], b[g]);
  }
  return gaps;
}

double keep_in_bounds(double x, double lo, double hi, BoundsHandling handling) {
  if (handling == BoundsHandling::reflect) {
    if (x > hi) x = hi - (x - hi);
    else if (x < lo) x = lo + (lo - x);
  }
  return std::clamp(x, lo, hi);
}

bool mutate(std::vector<double>& genes, const Bounds& bounds, const GaSettings& s, Rng& rng) {
  if (!rng.bernoulli(s.individual_mutation_probability)) return false;
  bool any = false;
  for (std::size_t g = 0; g < genes.size(); ++g) {
    if (!rng.bernoulli(s.gene_mutation_probability)) continue;
    any = true;
    const double scale = s.mutation_scale == MutationScale::range ? bounds.hi[g] - bounds.lo[g] : std::fabs(genes[g]);
    const double size = s.mutation_rate * scale;
    const double step = s.mutation_step == MutationStep::uniform ? rng.uniform(-size, size)
                                                                 : (rng.bernoulli(0.5) ? size : -size);
    genes[g] = keep_in_bounds(genes[g] + step, bounds.lo[g], bounds.hi[g], s.bounds_handling);
  }
  return any;
}

Offspring breed_pair(std::span<const std::vector<double>> genomes, std::span<const double> fitness,
                     const Bounds& bounds, const GaSettings& s, Rng& rng) {
  Offspring o;
  std::array<std::size_t, 2> a{}, b{};
  o.parent_a = tournament(fitness, s.tournament_win_probability, rng, &a);
  o.parent_b = tournament(fitness, s.tournament_win_probability, rng, &b);
  o.contestants = {a[0], a[1], b[0], b[1]};
  o.a = genomes[o.parent_a];
  o.b = genomes[o.parent_b];
  o.crossed = rng.bernoulli(s.crossover_probability);
  if (o.crossed) crossover(o.a, o.b, s.crossover_points, rng);
  mutate(o.a, bounds, s, rng);
  mutate(o.b, bounds, s, rng);
  return o;
}

}  // namespace pdw::ga
