#pragma once
// The next generation's breeding as far as it is known while this generation's batch runs.  A
// tournament draws its contestants and its decision without looking at any fitness, and crossover
// and mutation draw a fixed count of numbers too (operators.hpp), so each pair of generation g + 1
// (the generator's state when it is bred, its four contestants) is known before g is evaluated.
// Once its contestants are, the pair can be bred as next_generation will breed it and its children
// evaluated early, on workers that would otherwise wait for g's slowest walker (docs/mpi.md, "The
// straggler bound").  next_generation still breeds for itself and only finds the evaluations: a
// wrong guess (the stage advanced, say) costs an unused evaluation, never a different result.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "ga/evaluator.hpp"
#include "ga/operators.hpp"
#include "ga/problem.hpp"
#include "ga/rng.hpp"
#include "ga/settings.hpp"
#include "ga/state.hpp"

namespace pdw::ga {

// What next_generation and the lookahead share, so that the two cannot drift apart.
// The evaluation as the GA scores it: a failure or a NaN fitness is failed, at worst_fitness.
Evaluation scored(const GaSettings& settings, Evaluation e);
// The parent (index into genomes) whose evaluation a child keeps: the one it copies bit for bit,
// when the settings reuse unchanged evaluations; none when it needs an evaluation of its own.
std::optional<std::size_t> unchanged_parent(const GaSettings& settings, const std::vector<double>& child,
                                            const Offspring& pair, std::span<const std::vector<double>> genomes);
// A child's cost hint, which orders the jobs: the costlier of its parents' walks.
double child_cost_hint(const Problem& problem, const Evaluation& parent_a, const Evaluation& parent_b);
// How many of a generation's pairs next_generation breeds, and how many children of pair k it keeps.
std::size_t pairs_bred(const GaSettings& settings);
std::size_t children_kept(const GaSettings& settings, std::size_t pair);

struct PlannedPair {
  RngState start{};                          // the generator when the pair is bred
  std::array<std::size_t, 4> contestants{};  // population slots whose fitness decides its parents
};

// The pairs next_generation breeds from a population of `genomes` with the generator at `rng`.
std::vector<PlannedPair> plan_pairs(std::span<const std::vector<double>> genomes, const Bounds& bounds,
                                    const GaSettings& settings, const RngState& rng);

// The next generation's children as a Lookahead for the batch that completes `population`: one
// piece per pair, needing the batch's evaluations of its contestants.
class BreedingLookahead final : public Lookahead {
 public:
  // `population`: the generation being completed (its other slots already evaluated), which must
  // outlive the lookahead; batch[j]: the slot the batch's genome j fills; `rng`: the generator after
  // this generation's breeding; `context`: the batch's.
  BreedingLookahead(const Problem& problem, const GaSettings& settings, const std::vector<Individual>& population,
                    std::span<const std::size_t> batch, const RngState& rng, const EvaluationContext& context);

  EvaluationContext context() const override { return context_; }
  std::size_t pieces() const override { return pairs_.size(); }
  const std::vector<std::size_t>& needs(std::size_t piece) const override { return needs_[piece]; }
  std::vector<Guess> guesses(std::size_t piece, std::span<const Evaluation> results) const override;

 private:
  Evaluation evaluation_of(std::size_t slot, std::span<const Evaluation> results) const;

  const Problem& problem_;
  const GaSettings& settings_;
  const std::vector<Individual>& population_;
  Bounds bounds_;
  EvaluationContext context_;
  std::vector<std::vector<double>> genomes_;
  std::vector<std::optional<std::size_t>> batch_index_;  // per slot: its genome in the batch, if there
  std::vector<PlannedPair> pairs_;
  std::vector<std::vector<std::size_t>> needs_;
};

}  // namespace pdw::ga
