#include "breeding_dependencies.hpp"

#include <algorithm>
#include <cstring>

#include "ga/operators.hpp"
#include "ga/statistics.hpp"

namespace pdw::bench {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The two contestants of a tournament drawn from `rng` as ga::tournament draws them.
void draw_contestants(ga::Rng& rng, std::size_t n, std::vector<std::size_t>& into) {
  const std::size_t i = rng.below(n);
  std::size_t j = rng.below(n - 1);
  if (j >= i) ++j;
  rng.bernoulli(0.5);  // the win decision: one draw whatever the probability
  into.push_back(i);
  into.push_back(j);
}

}  // namespace

std::vector<BredChild> evaluated_children(const ga::GaState& g, const ga::GaSettings& s, const ga::Bounds& bounds) {
  const std::size_t n = s.population;
  std::vector<double> fitness(n);
  std::vector<std::vector<double>> genomes(n);
  for (std::size_t i = 0; i < n; ++i) {
    fitness[i] = g.population[i].evaluation.fitness;
    genomes[i] = g.population[i].genes;
  }
  std::size_t next = std::min(s.elitism, n);
  std::vector<BredChild> out;
  ga::Rng rng = ga::Rng::from_state(g.rng);
  while (next < n) {
    ga::Rng probe = rng;
    std::vector<std::size_t> contestants;
    draw_contestants(probe, n, contestants);
    draw_contestants(probe, n, contestants);
    ga::Offspring o = ga::breed_pair(genomes, fitness, bounds, s, rng);
    for (std::vector<double>* child : {&o.a, &o.b}) {
      if (next == n) break;
      ++next;
      const bool reused = s.reuse_unchanged_evaluations &&
                          (same_bits(*child, genomes[o.parent_a]) || same_bits(*child, genomes[o.parent_b]));
      if (!reused) out.push_back({std::move(*child), contestants});
    }
  }
  return out;
}

}  // namespace pdw::bench
