#include "evolve/walker_problem.hpp"

#include <optional>
#include <stdexcept>

#include "sim/simulation_thread.hpp"

namespace pdw::evolve {

WalkerProblem::WalkerProblem(WalkerProblemSettings settings)
    : settings_(std::move(settings)), genes_(genome_genes(settings_.evolve_push)) {
  if (settings_.stages.empty()) throw std::invalid_argument("walker problem: at least one stage simulation is needed");
  if (settings_.slope_offsets.empty()) throw std::invalid_argument("walker problem: slope_offsets must hold at least one offset");
}

std::size_t WalkerProblem::dimension() const { return genes_.size(); }

ga::Bounds WalkerProblem::bounds() const {
  ga::Bounds b;
  for (const auto& g : genes_) {
    b.lo.push_back(g.info.lo);
    b.hi.push_back(g.info.name == theta_gene.name  ? settings_.theta_max
                   : g.info.name == push_gene.name ? settings_.push_max
                                                   : g.info.hi);
  }
  return b;
}

std::vector<std::string> WalkerProblem::outcome_names() const {
  return {"walking", "fell", "stalled", "blew_up", "ode_error"};  // the order of pdw::Outcome
}

void WalkerProblem::prepare_thread() const { prepare_simulation_thread(); }

Walker WalkerProblem::walker(std::span<const double> genes) const {
  Walker w;
  w.slope = settings_.slope;
  w.gravity = settings_.gravity;
  w.options.stance_knee_latch = settings_.stance_knee_latch;
  w.options.initial_push = settings_.fixed_push;  // unless the genome carries the push
  for (std::size_t i = 0; i < genes_.size(); ++i) genes_[i].in(w) = genes[i];
  return w;
}

std::vector<double> WalkerProblem::genome(const Walker& walker) const {
  std::vector<double> g;
  for (const auto& gene : genes_) g.push_back(gene.of(walker));
  return g;
}

SimSettings WalkerProblem::stage_sim(int parameter) const {
  const auto& stage = settings_.stages.at(static_cast<std::size_t>(parameter));
  SimSettings s = settings_.sim;
  s.max_time = stage.max_time;
  s.max_steps = stage.max_steps;
  s.sample_interval = 0;
  s.scene_interval = 0;
  return s;
}

double WalkerProblem::cost_hint(const ga::Evaluation& previous) const {
  const auto m = WalkerMetrics::from(previous.metrics);
  return m ? m->sim_time : 0.0;
}

const char* to_string(FitnessMode mode) { return mode == FitnessMode::stability ? "stability" : "paper"; }

FitnessMode parse_fitness_mode(const std::string& name) {
  if (name == "paper") return FitnessMode::paper;
  if (name == "stability") return FitnessMode::stability;
  throw std::invalid_argument("fitness '" + name + "': expected paper or stability");
}

namespace {

// The stability score at each slope offset: fitness their mean, the ODE walk reported the shortest.
ga::Evaluation evaluate_stability(Walker w, const WalkerProblemSettings& settings) {
  ga::Evaluation e;
  double sum = 0.0;
  std::optional<StabilityScore> reported;
  for (double offset : settings.slope_offsets) {
    w.slope = settings.slope + offset;
    const StabilityScore s = stability_score(w, settings.sim, settings.stability);
    sum += s.fitness;
    if (!reported || s.ode_steps < reported->ode_steps) reported = s;
  }
  e.metrics = WalkerMetrics{static_cast<double>(reported->ode_steps), reported->ode_distance, reported->ode_time}.values();
  e.outcome = static_cast<int>(reported->ode_outcome);
  e.failed = reported->ode_outcome == Outcome::blew_up || reported->ode_outcome == Outcome::ode_error;
  e.fitness = sum / static_cast<double>(settings.slope_offsets.size());
  return e;
}

}  // namespace

ga::Evaluation WalkerProblem::evaluate(std::span<const double> genes, const ga::EvaluationContext& context) const {
  if (settings_.fitness == FitnessMode::stability) return evaluate_stability(walker(genes), settings_);
  const SimSettings sim = stage_sim(context.parameter);
  const FitnessWeights& weights = settings_.stages.at(static_cast<std::size_t>(context.parameter)).weights;
  ga::Evaluation e;
  double fitness_sum = 0.0, sim_time = 0.0;
  // Reported: the first failed run (blow-up, ODE error) if any, else the one with the fewest steps.
  std::optional<SimResult> reported;
  Walker w = walker(genes);
  for (double offset : settings_.slope_offsets) {
    w.slope = settings_.slope + offset;
    const SimResult r = simulate(w, sim);
    fitness_sum += fitness(r, weights);
    sim_time += r.sim_time;
    const bool failed = r.outcome == Outcome::blew_up || r.outcome == Outcome::ode_error;
    if (!e.failed && (failed || !reported || r.steps < reported->steps)) reported = r;
    e.failed = e.failed || failed;
  }
  e.metrics = WalkerMetrics{static_cast<double>(reported->steps), reported->distance, sim_time}.values();
  e.outcome = static_cast<int>(reported->outcome);
  e.fitness = fitness_sum / static_cast<double>(settings_.slope_offsets.size());
  return e;
}

}  // namespace pdw::evolve
