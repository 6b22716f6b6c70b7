#include "app/evolve_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "app/ga_checkpoint.hpp"
#include "app/progress.hpp"
#include "ga/algorithm.hpp"
#include "io/atomic_file.hpp"
#include "io/walker_file.hpp"

namespace pdw::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

nlohmann::json robustness_json(const evolve::RobustnessReport& r, const evolve::RobustnessSettings& s) {
  nlohmann::json variants = nlohmann::json::array();
  for (const auto& v : r.variants)
    variants.push_back({{"variant", v.name}, {"steps", v.steps}, {"outcome", std::string(to_string(v.outcome))}, {"passed", v.passed}});
  return {{"passed", r.passed}, {"required_steps", s.required_steps}, {"nominal_steps", r.nominal_steps}, {"variants", variants}};
}

int best_steps(const ga::GenerationStats& h) { return h.best_metrics.empty() ? 0 : static_cast<int>(h.best_metrics[0]); }

std::string progress_line(const std::string& phase, const ga::GaState& st, std::size_t generations, double evals_per_s,
                          double eta) {
  const auto& h = st.history.back();
  std::ostringstream s;
  s << std::setprecision(4) << phase << "gen " << st.generation << "/" << generations << "  stage " << h.stage_name
    << "  best " << h.best << "  mean " << h.mean << "  best steps " << best_steps(h) << "  " << std::setprecision(3)
    << evals_per_s << " evals/s  ETA " << static_cast<int>(eta) << " s";
  return s.str();
}

// One GA run in `dir` with a checkpoint and evolution.csv after every generation; continues from
// the checkpoint when resuming.  Stops when the settings' generations are done or `stop` says so
// (checked after every generation, so a resumed run stops where the uninterrupted one did).
ga::GaState run_phase(const ga::Problem& problem, const ga::GaSettings& settings, ga::Evaluator& evaluator,
                      const fs::path& dir, bool resume, std::uint64_t seed, const std::string& phase,
                      const std::function<ga::GaState()>& start,
                      const std::function<bool(const ga::GaState&)>& stop = {}) {
  fs::create_directories(dir);
  const auto checkpoint = dir / "checkpoint.json";
  ga::GaState state;
  const bool new_timing = !fs::exists(dir / "timing.csv");
  std::ofstream timing(dir / "timing.csv", std::ios::app);  // appended to on --resume
  if (new_timing) timing << "generation,wall_seconds\n";    // generation 0 = the initial population
  if (resume && fs::exists(checkpoint)) {
    state = read_ga_checkpoint(checkpoint);
    if (state.seed != seed)
      throw std::runtime_error("--resume: checkpoint '" + checkpoint.string() + "' was made with seed " +
                               std::to_string(state.seed) + ", the config says " + std::to_string(seed));
  } else {
    const auto s0 = Clock::now();
    state = start();
    write_ga_checkpoint(checkpoint, state);
    timing << 0 << "," << std::chrono::duration<double>(Clock::now() - s0).count() << "\n" << std::flush;
  }
  io::write_file_atomically(dir / "evolution.csv", evolution_csv(state));
  Progress progress;
  const auto t0 = Clock::now();
  const std::size_t first = state.generation;
  const std::uint64_t evals0 = state.evaluations;
  while (!ga::finished(settings, state) && !(stop && stop(state))) {
    const auto g0 = Clock::now();
    ga::next_generation(problem, settings, state, evaluator);
    write_ga_checkpoint(checkpoint, state);
    io::write_file_atomically(dir / "evolution.csv", evolution_csv(state));
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    timing << state.generation << "," << std::chrono::duration<double>(Clock::now() - g0).count() << "\n" << std::flush;
    const double rate = elapsed > 0 ? static_cast<double>(state.evaluations - evals0) / elapsed : 0.0;
    const double per_gen = elapsed / static_cast<double>(state.generation - first);
    progress.update(progress_line(phase, state, settings.generations, rate,
                                  per_gen * static_cast<double>(settings.generations - state.generation)));
  }
  progress.done();
  return state;
}

struct Choice {
  std::vector<double> genes;
  double fitness = 0.0;
  evolve::RobustnessReport report;
  bool robust = false;
  std::size_t checked = 0;
  int rejected = 0;
};

using RobustnessCache = std::map<std::vector<double>, evolve::RobustnessReport>;

// The state's distinct genomes, fittest first (the stage's best ever leading), are checked for
// robustness; the first that passes wins.  If none passes, the fittest is kept, marked not robust.
// `cache` (may be null) remembers reports across calls: a genome is simulated once.
Choice choose_robust(const evolve::WalkerProblem& problem, const ga::GaState& state, const ExperimentConfig& config,
                     RobustnessCache* cache = nullptr) {
  std::vector<const ga::Individual*> ranked;
  ranked.push_back(&ga::current_best(state).individual);
  for (const auto& ind : state.population) ranked.push_back(&ind);
  std::stable_sort(ranked.begin() + 1, ranked.end(),
                   [](const auto* a, const auto* b) { return a->evaluation.fitness > b->evaluation.fitness; });
  Choice c;
  std::vector<std::vector<double>> seen;
  for (const auto* ind : ranked) {
    if (seen.size() >= std::max<std::size_t>(config.robustness_candidates, 1)) break;
    if (std::find(seen.begin(), seen.end(), ind->genes) != seen.end()) continue;
    seen.push_back(ind->genes);
    const auto check = [&] {
      return evolve::check_robustness(problem.walker(ind->genes), problem.settings().sim, config.robustness, config.threads);
    };
    RobustnessCache::iterator hit;
    if (cache && (hit = cache->find(ind->genes)) == cache->end()) hit = cache->emplace(ind->genes, check()).first;
    const evolve::RobustnessReport report = cache ? hit->second : check();
    if (seen.size() == 1) c = {ind->genes, ind->evaluation.fitness, report, false, 0, 0};
    if (report.passed) {
      c.genes = ind->genes;
      c.fitness = ind->evaluation.fitness;
      c.report = report;
      c.robust = true;
      break;
    }
    ++c.rejected;
  }
  c.checked = seen.size();
  return c;
}

void write_results(const fs::path& dir, const evolve::WalkerProblem& problem, const ga::GaState& state,
                   const ExperimentConfig& config, const Choice& c, const nlohmann::json& extra) {
  nlohmann::json report = {{"fitness", c.fitness},
                           {"stage", state.stage},
                           {"generation", state.generation},
                           {"robust", c.robust},
                           {"robustness", robustness_json(c.report, config.robustness)},
                           {"candidates_checked", c.checked},
                           {"candidates_rejected", c.rejected}};
  report.update(extra);
  const nlohmann::json provenance = {{"made_by", "pdw evolve"}, {"seed", config.seed}, {"config", to_json(config)}};
  io::save_walker_file(dir / "best.json", problem.walker(c.genes), config.problem.theta_max, provenance, report);
  nlohmann::json population = nlohmann::json::array();
  for (const auto& ind : state.population) population.push_back({{"genes", ind.genes}, {"fitness", ind.evaluation.fitness}});
  io::write_file_atomically(dir / "population.json", population.dump(1) + "\n");
}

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

// Generation 0: the previous curriculum step's population, else config.start_from's walkers and
// mutated clones of them in turn (as the paper's final step clones one), else uniform in the ranges.
// A start walker must lie inside `allowed` (the run's own ranges); inside those, a gene above a bound
// the curriculum lowered is clamped onto it, as a carried-over population's would be.
ga::GaState first_population(const evolve::WalkerProblem& problem, const ExperimentConfig& config,
                             ga::Evaluator& evaluator, const ga::GaState* previous, const ga::Bounds& allowed) {
  if (previous) return ga::start_from_genomes(problem, config.ga, genomes_within(*previous, problem.bounds()), config.seed, evaluator);
  if (config.start_from.empty()) return ga::start_uniform(problem, config.ga, config.seed, evaluator);
  std::vector<std::vector<double>> genomes;
  for (const auto& path : config.start_from) {
    const auto genome = problem.genome(io::load_walker_file(path).walker);
    for (std::size_t i = 0; i < genome.size(); ++i)
      if (!(genome[i] >= allowed.lo[i] && genome[i] <= allowed.hi[i])) {
        std::ostringstream s;
        s << "walker.start_from '" << path.string() << "': "
          << (i < gene_count ? std::string(gene_table[i].name) : std::string("initial_push")) << " = " << genome[i]
          << " lies outside this run's range [" << allowed.lo[i] << ", " << allowed.hi[i] << "]";
        throw std::runtime_error(s.str());
      }
    genomes.push_back(clamped(genome, problem.bounds()));
  }
  return ga::start_from_clones(problem, config.ga, genomes, config.seed, evaluator);
}

// Section 6: 20 clones of the best, refined on the mean hip displacement alone, in DIR/refine.
std::pair<evolve::WalkerProblem, ga::GaState> refine(const ExperimentConfig& config, const std::vector<double>& best,
                                                     const fs::path& out, bool resume) {
  evolve::WalkerProblemSettings ps = config.problem;
  ps.stages.push_back({config.refine.max_time, 0, config.refine.weights});
  evolve::WalkerProblem problem(ps);
  const ga::GaSettings settings = ga::refinement_settings(static_cast<int>(ps.stages.size() - 1), config.refine.generations);
  ga::Evaluator evaluator(problem, config.threads);
  auto state = run_phase(problem, settings, evaluator, out / "refine", resume, config.seed, "refine ",
                         [&] { return ga::start_from_genome(problem, settings, best, config.seed, evaluator); });
  return {std::move(problem), std::move(state)};
}

EvolveOutcome finish(const ExperimentConfig& config, const evolve::WalkerProblem& problem, ga::GaState state,
                     const fs::path& out, bool resume, nlohmann::json extra = nlohmann::json::object(),
                     RobustnessCache* cache = nullptr) {
  Choice choice = choose_robust(problem, state, config, cache);
  if (config.refine.generations > 0) {
    auto [refine_problem, refined] = refine(config, choice.genes, out, resume);
    Choice after = choose_robust(refine_problem, refined, config);
    extra["refined"] = {{"robust", after.robust}, {"steps", after.report.nominal_steps}};
    // The refinement's fitness is another scale, and it may walk fewer steps: keep its walker only
    // if it passes the robustness check, so the GA's best is never lost to it.
    if (after.robust) choice = after;
  }
  write_results(out, problem, state, config, choice, extra);
  return {out / "best.json", choice.robust, choice.report.nominal_steps};
}

// The ranges of a curriculum's widest step: what a start walker must lie inside.
ga::Bounds widest_bounds(const ExperimentConfig& config) {
  auto widest = config.problem;
  const auto& cur = config.curriculum;
  if (!cur.push_max.empty()) widest.push_max = std::max(widest.push_max, *std::ranges::max_element(cur.push_max));
  if (!cur.theta_max.empty()) widest.theta_max = std::max(widest.theta_max, *std::ranges::max_element(cur.theta_max));
  return evolve::WalkerProblem(widest).bounds();
}

EvolveOutcome run_slope_curriculum(const ExperimentConfig& config, const fs::path& out, bool resume) {
  const auto& cur = config.curriculum;
  std::string csv = "slope,push_max,theta_max,generations,best_steps,reached\n";
  std::optional<ga::GaState> previous;
  double steepest = std::nan("");
  EvolveOutcome result;
  const ga::Bounds allowed = widest_bounds(config);
  for (std::size_t i = 0; i < cur.slopes.size(); ++i) {
    ExperimentConfig c = config;
    c.problem.slope = cur.slopes[i];
    if (!cur.push_max.empty()) c.problem.push_max = cur.push_max[i];
    if (!cur.theta_max.empty()) c.problem.theta_max = cur.theta_max[i];
    c.ga.generations = cur.generations_per_slope;
    const evolve::WalkerProblem problem(c.problem);
    ga::Evaluator evaluator(problem, c.threads);
    std::ostringstream name;
    name << "slope-" << std::setprecision(6) << cur.slopes[i];
    if (!cur.push_max.empty()) name << "-push-" << cur.push_max[i];
    if (!cur.theta_max.empty()) name << "-theta-" << cur.theta_max[i];
    const fs::path dir = out / name.str();
    RobustnessCache checked;
    const auto reached = [&](const ga::GaState& s) {
      return best_steps(s.history.back()) >= cur.advance_steps &&
             (!cur.advance_robust || choose_robust(problem, s, c, &checked).robust);
    };
    const ga::GaState state = run_phase(problem, c.ga, evaluator, dir, resume, c.seed, name.str() + " ", [&] {
      return first_population(problem, c, evaluator, previous ? &*previous : nullptr, allowed);
    }, reached);
    const bool ok = reached(state);
    std::ostringstream row;
    row << std::setprecision(6) << c.problem.slope << "," << (c.problem.evolve_push ? c.problem.push_max : c.problem.fixed_push)
        << "," << c.problem.theta_max << "," << state.generation << "," << best_steps(state.history.back()) << ","
        << (ok ? 1 : 0) << "\n";
    csv += row.str();
    io::write_file_atomically(out / "curriculum.csv", csv);
    if (!ok) {  // keep the stalled step's best too (robustness-checked, no refinement)
      write_results(dir, problem, state, c, choose_robust(problem, state, c, &checked),
                    {{"slope_curriculum_step", i}, {"reached", false}});
      if (std::isnan(steepest)) {
        std::ostringstream s;
        s << "slope curriculum: no walker " << (cur.advance_robust ? "passed the robustness check with " : "reached ")
          << cur.advance_steps << " steps at the first slope " << cur.slopes[0] << " (its best walker: "
          << (dir / "best.json").string() << ")";
        throw std::runtime_error(s.str());
      }
      break;
    }
    steepest = cur.slopes[i];
    result = finish(c, problem, state, dir, resume, {{"slope_curriculum_step", i}}, &checked);
    previous = state;
  }
  std::ifstream steepest_walker(result.best_walker);
  std::stringstream text;
  text << steepest_walker.rdbuf();
  io::write_file_atomically(out / "best.json", text.str());  // a kill never leaves half a best.json
  result.best_walker = out / "best.json";
  return result;
}

}  // namespace

EvolveOutcome run_evolution(const ExperimentConfig& config, const fs::path& out, bool resume) {
  fs::create_directories(out);
  io::write_file_atomically(out / "config.json", to_json(config).dump(2) + "\n");
  if (!config.curriculum.slopes.empty()) return run_slope_curriculum(config, out, resume);
  const evolve::WalkerProblem problem(config.problem);
  ga::validate(config.ga, problem);
  ga::Evaluator evaluator(problem, config.threads);
  const auto goal_reached = [&](const ga::GaState& s) {
    return config.goal_steps > 0 && best_steps(s.history.back()) >= config.goal_steps;
  };
  ga::GaState state = run_phase(problem, config.ga, evaluator, out, resume, config.seed, "",
                                [&] { return first_population(problem, config, evaluator, nullptr, problem.bounds()); }, goal_reached);
  return finish(config, problem, std::move(state), out, resume);
}

}  // namespace pdw::app
