#include "evolve/seeding.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "ga/algorithm.hpp"

namespace pdw::evolve {
namespace {

// `genome` moved inside `bounds` (a curriculum step may lower a bound).
std::vector<double> clamped(std::vector<double> genome, const ga::Bounds& bounds) {
  for (std::size_t i = 0; i < genome.size(); ++i) genome[i] = std::clamp(genome[i], bounds.lo[i], bounds.hi[i]);
  return genome;
}

std::vector<std::vector<double>> genomes_within(const ga::GaState& state, const ga::Bounds& bounds) {
  std::vector<std::vector<double>> genomes;
  for (const auto& ind : state.population) genomes.push_back(clamped(ind.genes, bounds));
  return genomes;
}

}  // namespace

ga::GaState first_population(const WalkerProblem& problem, const ExperimentConfig& config, ga::Evaluator& evaluator,
                             const ga::GaState* previous, const ga::Bounds& allowed) {
  if (previous) return ga::start_from_genomes(problem, config.ga, genomes_within(*previous, problem.bounds()), config.seed, evaluator);
  if (config.start_from.empty()) return ga::start_uniform(problem, config.ga, config.seed, evaluator);
  std::vector<std::vector<double>> genomes;
  for (const auto& start : config.start_from) {
    const auto genome = problem.genome(start.walker);
    for (std::size_t i = 0; i < genome.size(); ++i)
      if (!(genome[i] >= allowed.lo[i] && genome[i] <= allowed.hi[i])) {
        std::ostringstream s;
        s << "walker.start_from '" << start.path.string() << "': "
          << problem.genes()[i].info.name << " = " << genome[i]
          << " lies outside this run's range [" << allowed.lo[i] << ", " << allowed.hi[i] << "]";
        throw std::runtime_error(s.str());
      }
    genomes.push_back(clamped(genome, problem.bounds()));
  }
  return ga::start_from_clones(problem, config.ga, genomes, config.seed, evaluator);
}

ga::Bounds widest_bounds(const ExperimentConfig& config) {
  auto widest = config.problem;
  const auto& cur = config.curriculum;
  if (!cur.push_max.empty()) widest.push_max = std::max(widest.push_max, *std::ranges::max_element(cur.push_max));
  if (!cur.theta_max.empty()) widest.theta_max = std::max(widest.theta_max, *std::ranges::max_element(cur.theta_max));
  return WalkerProblem(widest).bounds();
}

}  // namespace pdw::evolve
