#include "breeding_dependencies.hpp"

#include <algorithm>

#include "ga/breeding_lookahead.hpp"
#include "ga/operators.hpp"

namespace pdw::bench {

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
    ga::Offspring o = ga::breed_pair(genomes, fitness, bounds, s, rng);
    const std::vector<std::size_t> contestants(o.contestants.begin(), o.contestants.end());
    for (std::vector<double>* child : {&o.a, &o.b}) {
      if (next == n) break;
      ++next;
      if (!ga::unchanged_parent(s, *child, o, genomes)) out.push_back({std::move(*child), contestants});
    }
  }
  return out;
}

}  // namespace pdw::bench
