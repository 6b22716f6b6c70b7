#pragma once
// `pdw frontier`'s search (docs/frontier.md): many independent CMA-ES runs (pagmo2's cmaes), each
// a *start*, over the walker's genes in the paper's ranges (θ up to theta_max, as the shipped
// configs widen it; the push fixed at 0 "from rest", or a gene in [0, 0.6] "with a push"),
// maximising frontier_value (frontier_objective.hpp) in the exact model.
//
// Start i draws everything from its own seed (mix of the search seed and i): its initial
// population (uniform in the box, or around a seed walker) and CMA-ES's sampling.  A start runs
// on one thread from beginning to end, so its result depends on neither the number of threads
// nor the order in which starts finish: bit-identical on 1 or N threads.  Finished starts are
// handed to a callback as they finish (the command checkpoints each one) and starts already done
// are passed in and skipped, so an interrupted search resumes where it stopped.

#include <cstdint>
#include <functional>
#include <vector>

#include "model/walker.hpp"
#include "search/frontier_objective.hpp"

namespace pdw::search {

struct SearchSettings {
  int starts = 100;
  std::uint64_t seed = 1;
  int population = 10;        // CMA-ES λ (pagmo needs at least 5)
  int generations = 6;        // after the initial population: evaluations = population × (generations + 1) + 1
  double sigma = 0.2;         // CMA-ES initial step, × each gene's range
  bool with_push = false;     // evolve the initial push (else 0: from rest)
  double theta_max = 0.6;     // θ's upper bound [rad] (the paper's 0.3 widened, as quick.toml)
  // Seed walkers: start i's initial population is seeds[i % n] and population − 1 points uniform
  // within ± seed_spread × range of it (clamped to the box).  Empty: uniform in the whole box.
  std::vector<Walker> seeds;
  double seed_spread = 0.1;
  Walker base;                // gravity and model options of every walker (genes, slope, push replaced)
  ObjectiveSettings objective;
  int threads = 0;            // 0 = every core
};

// Throws std::invalid_argument naming the first bad field.
void validate(const SearchSettings& settings);

// Genome order: genome_genes(with_push) (the 11 genes, then the push).
struct GeneBox {
  std::vector<double> lower, upper;
};
GeneBox gene_box(const SearchSettings& settings);
Walker walker_of(const std::vector<double>& genome, const SearchSettings& settings);
std::vector<double> genome_of(const Walker& walker, const SearchSettings& settings);  // clamped into the box

struct GenerationRecord {
  int generation = 0;           // 0: the initial population
  long long evaluations = 0;    // so far, in this start
  double best_score = -1.0;     // the start's best so far
};

struct StartResult {
  int start = 0;
  std::uint64_t seed = 0;                 // the start's own
  std::vector<double> genome;             // its best
  FrontierValue value;                    // of the best genome (re-evaluated)
  std::vector<GenerationRecord> convergence;
  long long evaluations = 0;
};

std::uint64_t start_seed(std::uint64_t seed, int start);

// One start, on the calling thread.
StartResult run_start(const SearchSettings& settings, int start);

// Every start not in `done` (results of earlier runs, any order), `threads` at a time; each one
// handed to `finished` as it finishes (calls serialised).  Returns all starts in start order.
std::vector<StartResult> run_search(const SearchSettings& settings, std::vector<StartResult> done,
                                    const std::function<void(const StartResult&)>& finished);

}  // namespace pdw::search
