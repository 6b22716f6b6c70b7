#pragma once
// Everything an evolution run can be told, in one struct of plain values.  Its fields are described
// once, with their keys, ranges, units, defaults and docs, in experiment_fields.hpp, which drives
// the readers (io/experiment_config_toml.hpp: TOML and JSON), the echo in every output
// (io/experiment_config_json.hpp) and assets/configs/paper.toml.  Start from paper_config(): the
// members below hold no defaults of their own.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "evolve/robustness.hpp"
#include "evolve/walker_problem.hpp"
#include "ga/settings.hpp"
#include "model/walker.hpp"

namespace pdw::evolve {

struct RefinementConfig {
  std::size_t generations{};  // the paper's final step (section 6); 0 = skip it
  double max_time{};
  FitnessWeights weights;
};

// Beyond the paper: a curriculum over slope, like its curriculum over simulation time.  Evolve at
// the first slope; once the best walker walks `advance_steps`, move to the next slope, seeding the
// population with the previous one.  Empty `slopes` = off.  `push_max` and `theta_max`, when not
// empty, hold one bound per slope: lowering them step by step walks a population that needs a push
// or a wide θ back to the paper's model (from rest, θ ≤ 0.3); genes above a new bound are clamped.
struct SlopeCurriculum {
  std::vector<double> slopes;
  std::vector<double> push_max;   // the evolved push's upper bound at each slope (needs evolve_push)
  std::vector<double> theta_max;  // θ's upper bound at each slope
  std::size_t generations_per_slope{};  // give up at a slope after this many generations
  int advance_steps{};                  // the best walker's steps that count as walking there
  bool advance_robust{};                // ... and only once one of the best passes the robustness check
};

// Beyond the paper: a winner counts only when certified (evolve/certify.hpp), on top of the
// robustness check.
struct CertifyConfig {
  bool required{};
};

struct StartWalker {
  std::filesystem::path path;  // the walker file, named in the echo and in messages
  Walker walker;
};

struct ExperimentConfig {
  WalkerProblemSettings problem;
  ga::GaSettings ga;
  std::uint64_t seed{};
  std::size_t threads{};  // 0 = all cores
  RefinementConfig refine;
  SlopeCurriculum curriculum;
  RobustnessSettings robustness;
  std::size_t robustness_candidates{};  // the best this many distinct genomes are checked
  CertifyConfig certify;
  // Walkers whose genomes, and mutated clones of them in turn, make the first population
  // (empty = uniform in the ranges), with the files they came from.
  std::vector<StartWalker> start_from;
  int goal_steps{};  // stop the GA once its best walker walks this many steps (0 = run every generation)
};

// Every field at its default (the paper's), with the paper's three stages (section 5.3).
ExperimentConfig paper_config();

}  // namespace pdw::evolve
