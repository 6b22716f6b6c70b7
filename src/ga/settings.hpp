#pragma once
// Every knob of the GA as a plain struct whose defaults are the paper's section 5 (see docs/ga.md
// for each choice the paper leaves open).  The app layer loads it from TOML; validate() throws
// std::invalid_argument naming the field and the bad value.

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "ga/problem.hpp"

namespace pdw::ga {

// What a mutation step is a fraction of.
enum class MutationScale {
  range,  // (hi - lo) of the gene: the same reach in every gene, and a gene at 0 still moves
  value,  // |x| of the gene itself: the paper's section 6 wording ("10 % of their value")
};

// How the step is drawn, given its size s = mutation_rate * scale.
enum class MutationStep {
  uniform,  // uniform in [-s, +s]: continuous values (default)
  fixed,    // exactly +s or -s, sign at random: the most literal reading of "by 10 %"
};

// What happens to a gene pushed out of [lo, hi] by mutation.
enum class BoundsHandling {
  clamp,    // onto the bound: optima on a bound (common for the walker) are reached exactly
  reflect,  // mirrored back inside (then clamped if the step was larger than the range)
};

enum class Statistic {
  mean,     // over the population (finite values only)
  max,
  min,
  of_best,  // the metric of the fittest individual
};

enum class Comparison { at_least, at_most };

// Advance to the next stage when `statistic` of `metric` over the population compares to
// `threshold` (e.g. mean of "steps" at_least 1).  `metric` is a name from Problem::metric_names()
// or "fitness".  An empty metric means "no metric condition".
struct AdvanceCondition {
  std::string metric;
  Statistic statistic = Statistic::mean;
  Comparison comparison = Comparison::at_least;
  double threshold = 0.0;
};

struct Stage {
  std::string name = "stage";
  int parameter = 0;                // passed to the problem in EvaluationContext::parameter
  AdvanceCondition advance_when;    // checked after each generation of this stage
  std::size_t max_generations = 0;  // also advance after this many generations here (0 = no limit)
};
// The last stage never advances; the run ends after GaSettings::generations generations in all.

struct GaSettings {
  std::size_t population = 100;
  std::size_t generations = 300;  // generations after the initial population, all stages together

  // Selection (section 5): two distinct random individuals meet; the fitter becomes a parent
  // with this probability, else the other one.  Ties go to the lower population index.
  double tournament_win_probability = 0.8;

  // Crossover (section 5): with this probability the two parents exchange segments between
  // `crossover_points` cut points drawn without replacement among the dimension-1 gaps between
  // genes (all gaps when fewer exist); else both pass unchanged.  Two children per pair.
  double crossover_probability = 0.3;
  std::size_t crossover_points = 2;

  // Mutation (section 5): each child is considered for mutation with individual_probability
  // (1 in the main GA, 0.2 in the paper's final step); each gene of a considered child then
  // mutates with gene_probability by a step of mutation_rate times the scale.
  double individual_mutation_probability = 1.0;
  double gene_mutation_probability = 0.1;
  double mutation_rate = 0.1;
  MutationScale mutation_scale = MutationScale::range;
  MutationStep mutation_step = MutationStep::uniform;
  BoundsHandling bounds_handling = BoundsHandling::clamp;

  // Elitism (the paper is silent): the best `elitism` individuals pass unchanged to the next
  // generation, so the population's best never gets worse within a stage.
  std::size_t elitism = 1;

  // The score of a failed evaluation (thrown, NaN, or Evaluation::failed).
  double worst_fitness = -std::numeric_limits<double>::infinity();

  // An offspring identical to an already evaluated genome (no crossover, no mutation hit)
  // keeps that evaluation instead of a new one: evaluate() is pure, so the run is the same
  // bit for bit, only `evaluations` counts fewer calls.
  bool reuse_unchanged_evaluations = true;

  // While a generation's batch runs, tell the Evaluator the next generation's breeding plan, so it
  // can breed and evaluate a child on an idle worker as soon as the child's four tournament
  // contestants are evaluated (ga/breeding_lookahead.hpp).  The run is the same bit for bit either
  // way, `evaluations` included; off, a worker waits for the batch's slowest evaluation.
  bool speculate = true;

  // The curriculum (section 5.3).  One stage by default: parameter 0, no advance.
  std::vector<Stage> stages{Stage{}};
};

// The paper's final step (section 6): 20 clones of one genome, 20 % of them mutated (10 % of
// their genes by up to 10 % of their value), tournament with 30 % crossover, one stage whose
// parameter selects the problem's refinement fitness.  Start it with start_from_genome().
GaSettings refinement_settings(int stage_parameter, std::size_t generations);

// Throws std::invalid_argument naming the field, its value and what was expected.  Checks the
// stages' metric names against the problem's.
void validate(const GaSettings& settings, const Problem& problem);
void validate(const GaSettings& settings);  // the problem-independent part

// Names used in config files and checkpoints; parse_* throw std::invalid_argument on unknown names.
std::string_view to_string(MutationScale v);
std::string_view to_string(MutationStep v);
std::string_view to_string(BoundsHandling v);
std::string_view to_string(Statistic v);
std::string_view to_string(Comparison v);
MutationScale parse_mutation_scale(std::string_view s);
MutationStep parse_mutation_step(std::string_view s);
BoundsHandling parse_bounds_handling(std::string_view s);
Statistic parse_statistic(std::string_view s);
Comparison parse_comparison(std::string_view s);

}  // namespace pdw::ga
