#include "ga/breeding_lookahead.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pdw::ga {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::size_t bred_children(const GaSettings& s) { return s.population - std::min(s.elitism, s.population); }

}  // namespace

Evaluation scored(const GaSettings& s, Evaluation e) {
  if (e.failed || std::isnan(e.fitness)) {
    e.failed = true;
    e.fitness = s.worst_fitness;
  }
  return e;
}

std::optional<std::size_t> unchanged_parent(const GaSettings& s, const std::vector<double>& child, const Offspring& pair,
                                            std::span<const std::vector<double>> genomes) {
  if (!s.reuse_unchanged_evaluations) return std::nullopt;
  if (same_bits(child, genomes[pair.parent_a])) return pair.parent_a;
  if (same_bits(child, genomes[pair.parent_b])) return pair.parent_b;
  return std::nullopt;
}

double child_cost_hint(const Problem& problem, const Evaluation& parent_a, const Evaluation& parent_b) {
  return std::max(problem.cost_hint(parent_a), problem.cost_hint(parent_b));
}

std::size_t pairs_bred(const GaSettings& s) { return (bred_children(s) + 1) / 2; }

std::size_t children_kept(const GaSettings& s, std::size_t pair) {
  return std::min<std::size_t>(2, bred_children(s) - 2 * pair);
}

std::vector<PlannedPair> plan_pairs(std::span<const std::vector<double>> genomes, const Bounds& bounds,
                                    const GaSettings& s, const RngState& rng_state) {
  // Any fitness will do: breed_pair draws the same numbers whatever it is.
  const std::vector<double> fitness(genomes.size(), 0.0);
  Rng rng = Rng::from_state(rng_state);
  std::vector<PlannedPair> plan(pairs_bred(s));
  for (auto& pair : plan) {
    pair.start = rng.state();
    pair.contestants = breed_pair(genomes, fitness, bounds, s, rng).contestants;
  }
  return plan;
}

BreedingLookahead::BreedingLookahead(const Problem& problem, const GaSettings& settings,
                                     const std::vector<Individual>& population, std::span<const std::size_t> batch,
                                     const RngState& rng, const EvaluationContext& context)
    : problem_(problem),
      settings_(settings),
      population_(population),
      bounds_(problem.bounds()),
      context_(context),
      batch_index_(population.size()) {
  genomes_.reserve(population.size());
  for (const auto& ind : population) genomes_.push_back(ind.genes);
  for (std::size_t j = 0; j < batch.size(); ++j) batch_index_[batch[j]] = j;
  pairs_ = plan_pairs(genomes_, bounds_, settings_, rng);
  needs_.resize(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    for (std::size_t slot : pairs_[k].contestants)
      if (batch_index_[slot]) needs_[k].push_back(*batch_index_[slot]);
    std::sort(needs_[k].begin(), needs_[k].end());
    needs_[k].erase(std::unique(needs_[k].begin(), needs_[k].end()), needs_[k].end());
  }
}

Evaluation BreedingLookahead::evaluation_of(std::size_t slot, std::span<const Evaluation> results) const {
  return batch_index_[slot] ? scored(settings_, results[*batch_index_[slot]]) : population_[slot].evaluation;
}

std::vector<Guess> BreedingLookahead::guesses(std::size_t piece, std::span<const Evaluation> results) const {
  const PlannedPair& pair = pairs_[piece];
  std::vector<double> fitness(genomes_.size(), 0.0);  // breed_pair reads the contestants' only
  for (std::size_t slot : pair.contestants) fitness[slot] = evaluation_of(slot, results).fitness;
  Rng rng = Rng::from_state(pair.start);
  Offspring o = breed_pair(genomes_, fitness, bounds_, settings_, rng);
  const double cost = child_cost_hint(problem_, evaluation_of(o.parent_a, results), evaluation_of(o.parent_b, results));
  std::vector<Guess> out;
  std::vector<double>* children[] = {&o.a, &o.b};
  for (std::size_t c = 0; c < children_kept(settings_, piece); ++c)
    if (!unchanged_parent(settings_, *children[c], o, genomes_)) out.push_back({std::move(*children[c]), cost});
  return out;
}

}  // namespace pdw::ga
