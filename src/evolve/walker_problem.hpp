#pragma once
// The walker as a GA problem (the experiment layer): genome -> walker -> simulation -> equation 2.
// Genes are section 5.1's eleven, then the initial push when it is evolved (model/walker_genes.hpp).  Each
// curriculum stage (section 5.3) selects, through its parameter, a simulated time or step limit
// and the weights α, β, γ, μ.  Blow-ups and ODE errors are failures (scored worst by the GA);
// falls and stalls are scored normally by equation 2, as in the paper.  Metrics: WalkerMetrics.

#include <string>
#include <vector>

#include "evolve/fitness.hpp"
#include "evolve/walker_metrics.hpp"
#include "evolve/stability_fitness.hpp"
#include "ga/problem.hpp"
#include "model/walker.hpp"
#include "model/walker_genes.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

struct StageSimulation {
  double max_time = 60.0;  // simulated time of an evaluation in this stage
  int max_steps = 0;       // or a step limit (0 = none)
  FitnessWeights weights;
};

// What a genome is scored by: equation 2 on its ODE walk (the paper), or its gait's stability in
// the exact model (stability_fitness.hpp; metrics then of the exact model's walk).
enum class FitnessMode : int { paper, stability };
const char* to_string(FitnessMode mode);          // "paper", "stability"
FitnessMode parse_fitness_mode(const std::string& name);  // throws std::invalid_argument

struct WalkerProblemSettings {
  double slope = 0.2974;
  double gravity = 0.5099;
  bool evolve_push = false;       // the genome carries the initial push too
  double theta_max = 0.3;         // θ's upper bound (the paper's 0.3; its footnote 6 says too small)
  bool stance_knee_latch = false;
  double fixed_push = 0.0;        // the push when it is not evolved
  double push_max = push_gene.hi; // the evolved push's upper bound (a push curriculum lowers it to 0)
  // Each genome is simulated at slope + each offset; fitness is the mean of equation 2 over them and
  // its steps the fewest, so selection favours gaits that survive a steeper slope too (a slope
  // curriculum's look-ahead).  {0} = the paper: one simulation at the slope.
  std::vector<double> slope_offsets{0.0};
  SimSettings sim;                // dt, fall and stall limits...; max_time/max_steps come from the stage
  std::vector<StageSimulation> stages{StageSimulation{}};  // indexed by the GA stage's parameter
  FitnessMode fitness = FitnessMode::paper;
  StabilitySettings stability;    // with FitnessMode::stability
};

class WalkerProblem final : public ga::Problem {
 public:
  explicit WalkerProblem(WalkerProblemSettings settings);

  std::size_t dimension() const override;
  ga::Bounds bounds() const override;
  ga::Evaluation evaluate(std::span<const double> genes, const ga::EvaluationContext& context) const override;
  std::vector<std::string> metric_names() const override { return WalkerMetrics::names(); }
  std::vector<std::string> outcome_names() const override;
  void prepare_thread() const override;
  // A genome costs about what its parent cost: the simulated time of its evaluation.
  double cost_hint(const ga::Evaluation& previous) const override;

  Walker walker(std::span<const double> genes) const;
  // The genome of a walker (its genes, then its push when the push is evolved): walker()'s inverse.
  std::vector<double> genome(const Walker& walker) const;
  SimSettings stage_sim(int parameter) const;
  const WalkerProblemSettings& settings() const { return settings_; }
  // The genes of a genome, in its order.
  const std::vector<WalkerGene>& genes() const { return genes_; }

 private:
  WalkerProblemSettings settings_;
  std::vector<WalkerGene> genes_;
};

}  // namespace pdw::evolve
