#pragma once
// Which evaluations of generation g + 1 could start before generation g's batch ends: the GA's
// breeding draws the same random numbers whatever the fitness (ga/operators.hpp), so a pair of
// g + 1 is known but for its four tournament contestants' fitness.  Given the population of g
// (genes, fitness, the generator's state after breeding g) this replays g + 1's breeding as
// next_generation does (with its rules, ga/breeding_lookahead.hpp) and names, for each child it
// evaluates, the slots of g it waits for (evaluation_times.cpp checks each child against the run's).
#include <cstddef>
#include <vector>

#include "ga/problem.hpp"
#include "ga/settings.hpp"
#include "ga/state.hpp"

namespace pdw::bench {

struct BredChild {
  std::vector<double> genes;
  std::vector<std::size_t> contestants;  // population slots of g whose fitness decides the pair
};

// The children of g + 1 that next_generation evaluates, in its order (the batch's genome order).
std::vector<BredChild> evaluated_children(const ga::GaState& population_g, const ga::GaSettings& settings,
                                          const ga::Bounds& bounds);

}  // namespace pdw::bench
