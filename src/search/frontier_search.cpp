#include "search/frontier_search.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <random>
#include <stdexcept>

#include "core/number_text.hpp"
#include "core/thread_pool.hpp"
#include "model/walker_genes.hpp"

namespace pdw::search {
namespace {

std::vector<WalkerGene> genes_of(const SearchSettings& s) { return genome_genes(s.with_push); }

// pagmo's user-defined problem: minimise −frontier_value over the gene box.
struct FrontierProblem {
  SearchSettings settings;
  GeneBox box;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {-frontier_value(walker_of(x, settings), settings.objective).score};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {box.lower, box.upper}; }
  std::string get_name() const { return "pdw frontier: the steepest slope reached from the start"; }
};

// splitmix64: a well-mixed 64-bit value from any input.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The start's initial population: uniform in the box, or a seed walker and points around it.
// Drawn with the start's own generator, value by value, so it is the same on every platform's
// libstdc++ (uniform_real_distribution's one draw per value).
std::vector<pagmo::vector_double> initial_points(const SearchSettings& s, const GeneBox& box, int start, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<pagmo::vector_double> points;
  const std::size_t n = box.lower.size();
  std::vector<double> centre;
  if (!s.seeds.empty()) {
    centre = genome_of(s.seeds[static_cast<std::size_t>(start) % s.seeds.size()], s);
    points.push_back(centre);
  }
  while (static_cast<int>(points.size()) < s.population) {
    pagmo::vector_double x(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double range = box.upper[j] - box.lower[j];
      const double lo = centre.empty() ? box.lower[j] : std::max(box.lower[j], centre[j] - s.seed_spread * range);
      const double hi = centre.empty() ? box.upper[j] : std::min(box.upper[j], centre[j] + s.seed_spread * range);
      x[j] = lo + (hi - lo) * unit(rng);
    }
    points.push_back(std::move(x));
  }
  return points;
}

}  // namespace

void validate(const SearchSettings& s) {
  const auto bad = [](const std::string& field, double value, const std::string& expected) {
    throw std::invalid_argument("frontier search: " + field + " = " + significant_text(value, 6) + ", expected " + expected);
  };
  if (s.starts < 1 || s.starts > 100000) bad("starts", s.starts, "1..100000");
  if (s.population < 5 || s.population > 1000) bad("population", s.population, "5..1000 (pagmo's CMA-ES needs at least 5)");
  if (s.generations < 0 || s.generations > 100000) bad("generations", s.generations, "0..100000");
  if (!(s.sigma > 0.0 && s.sigma <= 1.0)) bad("sigma", s.sigma, "in (0, 1] (a fraction of each gene's range)");
  if (!(s.theta_max >= theta_gene.hi && s.theta_max <= 1.2)) bad("theta_max", s.theta_max, "in [0.3, 1.2] rad");
  if (!(s.seed_spread > 0.0 && s.seed_spread <= 1.0)) bad("seed_spread", s.seed_spread, "in (0, 1]");
  if (s.threads < 0) bad("threads", s.threads, ">= 0");
  validate(s.objective);
}

GeneBox gene_box(const SearchSettings& s) {
  GeneBox box;
  for (const WalkerGene& g : genes_of(s)) {
    box.lower.push_back(g.info.lo);
    box.upper.push_back(g.info.name == theta_gene.name ? s.theta_max : g.info.hi);
  }
  return box;
}

Walker walker_of(const std::vector<double>& genome, const SearchSettings& s) {
  const auto genes = genes_of(s);
  if (genome.size() != genes.size())
    throw std::invalid_argument("frontier search: a genome of " + std::to_string(genome.size()) + " values, expected " +
                                std::to_string(genes.size()));
  Walker w = s.base;
  w.options.initial_push = 0.0;
  for (std::size_t j = 0; j < genes.size(); ++j) genes[j].in(w) = genome[j];
  return w;
}

std::vector<double> genome_of(const Walker& walker, const SearchSettings& s) {
  const GeneBox box = gene_box(s);
  std::vector<double> x;
  for (const WalkerGene& g : genes_of(s)) x.push_back(g.of(walker));
  for (std::size_t j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], box.lower[j], box.upper[j]);
  return x;
}

std::uint64_t start_seed(std::uint64_t seed, int start) { return mix(mix(seed) ^ static_cast<std::uint64_t>(start)); }

StartResult run_start(const SearchSettings& s, int start) {
  StartResult r;
  r.start = start;
  r.seed = start_seed(s.seed, start);
  const GeneBox box = gene_box(s);
  std::mt19937_64 rng(r.seed);
  pagmo::population pop{pagmo::problem{FrontierProblem{s, box}}, 0u, static_cast<unsigned>(r.seed)};
  for (const auto& x : initial_points(s, box, start, rng)) pop.push_back(x);
  const auto record = [&](int generation) {
    r.convergence.push_back({generation, static_cast<long long>(pop.get_problem().get_fevals()), -pop.champion_f()[0]});
  };
  record(0);
  // One generation per call, the algorithm keeping its state (memory = true) and its generator;
  // no early stop on flat fitness (ftol, xtol 0): a population that all falls is flat at first.
  pagmo::cmaes cmaes(1u, -1, -1, -1, -1, s.sigma, 0.0, 0.0, true, true, static_cast<unsigned>(r.seed >> 32));
  for (int g = 1; g <= s.generations; ++g) {
    pop = cmaes.evolve(pop);
    record(g);
  }
  r.genome = pop.champion_x();
  r.value = frontier_value(walker_of(r.genome, s), s.objective);
  r.evaluations = static_cast<long long>(pop.get_problem().get_fevals()) + 1;
  return r;
}

std::vector<StartResult> run_search(const SearchSettings& s, std::vector<StartResult> done,
                                    const std::function<void(const StartResult&)>& finished) {
  validate(s);
  std::vector<StartResult> results(static_cast<std::size_t>(s.starts));
  std::vector<bool> have(results.size(), false);
  for (auto& d : done)
    if (d.start >= 0 && d.start < s.starts) {
      have[static_cast<std::size_t>(d.start)] = true;
      results[static_cast<std::size_t>(d.start)] = std::move(d);
    }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (!have[i]) todo.push_back(i);
  if (todo.empty()) return results;
  std::mutex m;
  ThreadPool pool(static_cast<std::size_t>(std::min<std::size_t>(s.threads == 0 ? std::max(1u, std::thread::hardware_concurrency())
                                                                               : static_cast<unsigned>(s.threads),
                                                                 todo.size())));
  pool.run(todo, [&](std::size_t i) {
    StartResult r = run_start(s, static_cast<int>(i));
    std::lock_guard lock(m);
    results[i] = std::move(r);
    if (finished) finished(results[i]);
  });
  return results;
}

}  // namespace pdw::search
