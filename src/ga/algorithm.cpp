#include "ga/algorithm.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/number_text.hpp"
#include "ga/breeding_lookahead.hpp"
#include "ga/operators.hpp"
#include "ga/statistics.hpp"

namespace pdw::ga {

namespace {

EvaluationContext context_for(const GaSettings& s, std::size_t stage) { return {stage, s.stages[stage].parameter}; }

// Whether the next generation is bred from the population this batch completes, so that the
// evaluator may start on its children early: there is one, speculation is on, and the stage is not
// about to advance by its generation count (a re-evaluation would come first).
bool look_ahead(const GaSettings& s, const GaState& state, bool stage_may_advance) {
  if (!s.speculate || finished(s, state)) return false;
  const Stage& stage = s.stages[state.stage];
  const bool last = state.stage + 1 == s.stages.size();
  return !(stage_may_advance && !last && stage.max_generations > 0 && state.generations_in_stage >= stage.max_generations);
}

// Evaluates the listed individuals in place and books the calls in the state's totals.  `cost`
// (empty, or one hint per listed individual) only orders the jobs.  With `ahead`, the evaluator
// learns the next generation's breeding plan (state.rng is the generator it starts from).
std::uint64_t evaluate_into(const GaSettings& s, GaState& state, const std::vector<std::size_t>& which,
                            Evaluator& evaluator, const std::vector<double>& cost, bool ahead) {
  std::vector<const std::vector<double>*> genomes;
  genomes.reserve(which.size());
  for (std::size_t i : which) genomes.push_back(&state.population[i].genes);
  std::vector<Evaluation> results(which.size());
  const EvaluationContext context = context_for(s, state.stage);
  std::optional<BreedingLookahead> next;
  if (ahead) next.emplace(evaluator.problem(), s, state.population, which, state.rng, context);
  evaluator.evaluate(genomes, context, results, cost, next ? &*next : nullptr);
  for (std::size_t k = 0; k < which.size(); ++k) {
    Evaluation& e = results[k];
    e = scored(s, std::move(e));
    ++state.outcome_totals[static_cast<std::size_t>(e.outcome)];
    if (e.failed) ++state.failures;
    state.population[which[k]].evaluation = std::move(e);
  }
  state.evaluations += which.size();
  return which.size();
}

std::vector<std::size_t> all_indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), std::size_t{0});
  return v;
}

void update_stage_best(GaState& state) {
  const std::size_t b = fittest_index(state.population);
  const Individual& ind = state.population[b];
  if (state.best_per_stage.size() <= state.stage) {
    state.best_per_stage.push_back({state.stage, state.generation, ind});
    assert(state.best_per_stage.size() == state.stage + 1);
  } else if (ind.evaluation.fitness > state.best_per_stage[state.stage].individual.evaluation.fitness) {
    state.best_per_stage[state.stage] = {state.stage, state.generation, ind};
  }
}

// Records the evaluated population, then moves to the next stage when due.
const GenerationStats& finish_generation(const GaSettings& s, GaState& state,
                                         std::uint64_t evaluations, Evaluator& evaluator) {
  GenerationStats stats = describe_population(state.population, state.outcome_names.size());
  stats.generation = state.generation;
  stats.stage = state.stage;
  stats.stage_name = s.stages[state.stage].name;
  update_stage_best(state);

  const Stage& stage = s.stages[state.stage];
  const bool last = state.stage + 1 == s.stages.size();
  const bool by_generations = stage.max_generations > 0 && state.generations_in_stage >= stage.max_generations;
  if (!last && (by_generations || condition_holds(stage.advance_when, state.population, state.metric_names))) {
    std::vector<double> cost;
    for (const auto& ind : state.population) cost.push_back(evaluator.problem().cost_hint(ind.evaluation));
    ++state.stage;
    state.generations_in_stage = 0;
    evaluations += evaluate_into(s, state, all_indices(state.population.size()), evaluator, cost,
                                 look_ahead(s, state, false));
    update_stage_best(state);
    stats.advanced = true;
  }
  stats.evaluations = evaluations;
  stats.total_evaluations = state.evaluations;
  state.history.push_back(std::move(stats));
  return state.history.back();
}

void check_same_problem(const Problem& problem, const Evaluator& evaluator) {
  if (&problem != &evaluator.problem())
    throw std::invalid_argument("GA: the Evaluator was built for a different Problem object than the one passed");
}

GaState empty_state(const Problem& problem, const GaSettings& s, std::uint64_t seed, const Evaluator& evaluator) {
  check_same_problem(problem, evaluator);
  validate(s, problem);
  GaState state;
  state.seed = seed;
  state.metric_names = problem.metric_names();
  state.outcome_names = problem.outcome_names();
  state.outcome_names.emplace_back(exception_outcome_name);
  state.outcome_totals.assign(state.outcome_names.size(), 0);
  state.population.resize(s.population);
  return state;
}

GaState evaluate_start(const GaSettings& s, GaState state, Rng& rng, Evaluator& evaluator) {
  state.rng = rng.state();
  const std::uint64_t n =
      evaluate_into(s, state, all_indices(state.population.size()), evaluator, {}, look_ahead(s, state, true));
  finish_generation(s, state, n, evaluator);
  return state;
}

std::vector<double> random_genome(const Bounds& b, Rng& rng) {
  std::vector<double> genes(b.lo.size());
  for (std::size_t g = 0; g < genes.size(); ++g) genes[g] = rng.uniform(b.lo[g], b.hi[g]);
  return genes;
}

void check_genome(const Problem& problem, const Bounds& b, std::span<const double> genome, const std::string& what) {
  if (genome.size() != problem.dimension())
    throw std::invalid_argument(what + " has " + std::to_string(genome.size()) + " genes, expected " +
                                std::to_string(problem.dimension()));
  for (std::size_t g = 0; g < genome.size(); ++g)
    if (!(genome[g] >= b.lo[g] && genome[g] <= b.hi[g]))
      throw std::invalid_argument(what + ": gene " + std::to_string(g) + " = " + exact_text(genome[g]) +
                                  " lies outside its bounds [" + exact_text(b.lo[g]) + ", " + exact_text(b.hi[g]) +
                                  "]");
}

}  // namespace

GaState start_uniform(const Problem& problem, const GaSettings& s, std::uint64_t seed, Evaluator& evaluator) {
  GaState state = empty_state(problem, s, seed, evaluator);
  const Bounds b = problem.bounds();
  Rng rng(seed);
  for (auto& ind : state.population) ind.genes = random_genome(b, rng);
  return evaluate_start(s, std::move(state), rng, evaluator);
}

GaState start_from_genome(const Problem& problem, const GaSettings& s, std::span<const double> genome,
                          std::uint64_t seed, Evaluator& evaluator) {
  return start_from_clones(problem, s, {std::vector<double>(genome.begin(), genome.end())}, seed, evaluator);
}

GaState start_from_clones(const Problem& problem, const GaSettings& s, const std::vector<std::vector<double>>& genomes,
                          std::uint64_t seed, Evaluator& evaluator) {
  if (genomes.empty()) throw std::invalid_argument("start_from_clones: no genome to clone");
  GaState state = empty_state(problem, s, seed, evaluator);
  const Bounds b = problem.bounds();
  for (std::size_t i = 0; i < genomes.size(); ++i)
    check_genome(problem, b, genomes[i], genomes.size() == 1 ? "start genome" : "start genome " + std::to_string(i));
  Rng rng(seed);
  for (std::size_t i = 0; i < state.population.size(); ++i) {
    state.population[i].genes = genomes[i % genomes.size()];
    if (i >= genomes.size()) mutate(state.population[i].genes, b, s, rng);
  }
  return evaluate_start(s, std::move(state), rng, evaluator);
}

GaState start_from_genomes(const Problem& problem, const GaSettings& s,
                           const std::vector<std::vector<double>>& genomes, std::uint64_t seed, Evaluator& evaluator) {
  GaState state = empty_state(problem, s, seed, evaluator);
  const Bounds b = problem.bounds();
  for (std::size_t i = 0; i < genomes.size(); ++i) check_genome(problem, b, genomes[i], "start genome " + std::to_string(i));
  Rng rng(seed);
  for (std::size_t i = 0; i < state.population.size(); ++i) {
    if (i < genomes.size()) {
      state.population[i].genes = genomes[i];
      continue;
    }
    state.population[i].genes = random_genome(b, rng);
  }
  return evaluate_start(s, std::move(state), rng, evaluator);
}

const GenerationStats& next_generation(const Problem& problem, const GaSettings& s, GaState& state,
                                       Evaluator& evaluator) {
  check_same_problem(problem, evaluator);
  const std::size_t n = s.population;
  if (state.population.size() != n)
    throw std::invalid_argument("GA state has " + std::to_string(state.population.size()) +
                                " individuals but settings.population = " + std::to_string(n));
  if (state.stage >= s.stages.size())
    throw std::invalid_argument("GA state is in stage " + std::to_string(state.stage) + " but settings have " +
                                std::to_string(s.stages.size()) + " stages");
  if (state.metric_names != problem.metric_names())
    throw std::invalid_argument("GA state was made with other metrics than the problem's (a checkpoint of another problem?)");
  if (state.outcome_names.size() != problem.outcome_names().size() + 1)
    throw std::invalid_argument("GA state was made with other outcomes than the problem's (a checkpoint of another problem?)");
  const Bounds b = problem.bounds();
  Rng rng = Rng::from_state(state.rng);
  const std::vector<Individual>& parents = state.population;
  std::vector<double> fitness(n);
  std::vector<std::vector<double>> genomes(n);
  for (std::size_t i = 0; i < n; ++i) {
    fitness[i] = parents[i].evaluation.fitness;
    genomes[i] = parents[i].genes;
  }

  std::vector<Individual> next;
  next.reserve(n);
  for (std::size_t i : ranked_indices(parents)) {
    if (next.size() == s.elitism) break;
    next.push_back(parents[i]);
  }
  std::vector<std::size_t> to_evaluate;
  std::vector<double> cost;  // of each child to evaluate: the costlier parent's hint
  // An offspring that is bit for bit one of its parents keeps that parent's evaluation.
  auto add_child = [&](std::vector<double>&& genes, const Offspring& o) {
    if (next.size() == n) return;
    Individual child;
    child.genes = std::move(genes);
    if (const auto same = unchanged_parent(s, child.genes, o, genomes)) {
      child.evaluation = parents[*same].evaluation;
    } else {
      to_evaluate.push_back(next.size());
      cost.push_back(child_cost_hint(problem, parents[o.parent_a].evaluation, parents[o.parent_b].evaluation));
    }
    next.push_back(std::move(child));
  };
  while (next.size() < n) {
    Offspring o = breed_pair(genomes, fitness, b, s, rng);
    add_child(std::move(o.a), o);
    add_child(std::move(o.b), o);
  }
  state.population = std::move(next);
  state.rng = rng.state();
  ++state.generation;
  ++state.generations_in_stage;
  const std::uint64_t evaluations = evaluate_into(s, state, to_evaluate, evaluator, cost, look_ahead(s, state, true));
  return finish_generation(s, state, evaluations, evaluator);
}

bool finished(const GaSettings& s, const GaState& state) { return state.generation >= s.generations; }

GaState run(const Problem& problem, const GaSettings& s, std::uint64_t seed, Evaluator& evaluator,
            const std::function<bool(const GaState&, const GenerationStats&)>& on_generation) {
  GaState state = start_uniform(problem, s, seed, evaluator);
  if (on_generation && !on_generation(state, state.history.back())) {
    evaluator.discard_speculation();
    return state;
  }
  while (!finished(s, state)) {
    const auto& stats = next_generation(problem, s, state, evaluator);
    if (on_generation && !on_generation(state, stats)) break;
  }
  evaluator.discard_speculation();
  return state;
}

}  // namespace pdw::ga
