#pragma once
// The variation operators of section 5, as free functions over genes and an Rng.  Each draws its
// random numbers in a fixed order that depends only on its inputs and settings, never on timing.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "ga/problem.hpp"
#include "ga/rng.hpp"
#include "ga/settings.hpp"

namespace pdw::ga {

// Binary tournament: two distinct indices drawn uniformly from [0, fitness.size()); the fitter
// (ties: the lower index) is returned with probability win_probability, else the other.
// Draws: two below(), one bernoulli(), whatever the fitness.  Needs fitness.size() >= 2.  Reads the
// fitness of the two contestants only, and writes them (drawn order) to `contestants` when given.
std::size_t tournament(std::span<const double> fitness, double win_probability, Rng& rng,
                       std::array<std::size_t, 2>* contestants = nullptr);

// Multi-point crossover in place: `points` distinct cut positions in [1, dimension) (all of them
// when points >= dimension - 1), and a and b swap every other segment, starting with the second.
// Returns the sorted cuts it used.
std::vector<std::size_t> crossover(std::vector<double>& a, std::vector<double>& b, std::size_t points, Rng& rng);

// Mutation of one child in place per the settings (individual, then per-gene probabilities).
// Returns true when any gene was drawn for mutation.
bool mutate(std::vector<double>& genes, const Bounds& bounds, const GaSettings& settings, Rng& rng);

// One pair of offspring, the step of section 5: two tournaments pick the parents, then
// crossover with crossover_probability, then mutate() on each child.  Draw order: tournament a,
// tournament b, the crossover decision (and its cuts), mutation of a, mutation of b.  How many
// numbers it draws depends on neither fitness nor genes, and it reads the fitness of its four
// contestants only: the breeding of a generation is known, but for those, before the fitness is
// (breeding_lookahead.hpp).
struct Offspring {
  std::vector<double> a, b;
  std::size_t parent_a = 0, parent_b = 0;
  bool crossed = false;
  std::array<std::size_t, 4> contestants{};  // of tournament a, then of tournament b
};
Offspring breed_pair(std::span<const std::vector<double>> genomes, std::span<const double> fitness,
                     const Bounds& bounds, const GaSettings& settings, Rng& rng);

// Brings x back into [lo, hi] per the handling.
double keep_in_bounds(double x, double lo, double hi, BoundsHandling handling);

}  // namespace pdw::ga
