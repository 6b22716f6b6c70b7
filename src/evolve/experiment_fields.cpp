#include "evolve/experiment_fields.hpp"

#include <limits>
#include <type_traits>

#include "model/genes.hpp"
#include "sim/dt_range.hpp"

namespace pdw::evolve {
namespace {

// Row makers: `ref` is a generic lambda giving the member, `[](auto& c) -> auto& { return c.x; }`.
template <class Target, class Ref>
Field<Target> number(std::string key, Ref ref, double lo, double hi, double paper, std::string unit, std::string doc) {
  return {std::move(key), {SettingType::number, lo, hi, 0, 0, {}, std::move(unit), std::move(doc)}, paper,
          [ref](const Target& t) -> SettingValue { return static_cast<double>(ref(t)); },
          [ref](Target& t, const SettingValue& v) { ref(t) = std::get<double>(v); }};
}

template <class Target, class Ref>
Field<Target> integer(std::string key, Ref ref, std::int64_t lo, std::int64_t hi, std::int64_t paper, std::string unit,
                      std::string doc) {
  return {std::move(key), {SettingType::integer, 0, 0, lo, hi, {}, std::move(unit), std::move(doc)}, paper,
          [ref](const Target& t) -> SettingValue { return static_cast<std::int64_t>(ref(t)); },
          [ref](Target& t, const SettingValue& v) {
            auto& member = ref(t);
            member = static_cast<std::remove_reference_t<decltype(member)>>(std::get<std::int64_t>(v));
          }};
}

template <class Target, class Ref>
Field<Target> boolean(std::string key, Ref ref, bool paper, std::string doc) {
  return {std::move(key), {SettingType::boolean, 0, 0, 0, 0, {}, "", std::move(doc)}, paper,
          [ref](const Target& t) -> SettingValue { return static_cast<bool>(ref(t)); },
          [ref](Target& t, const SettingValue& v) { ref(t) = std::get<bool>(v); }};
}

template <class Target, class Ref>
Field<Target> numbers(std::string key, Ref ref, double lo, double hi, std::string unit, std::string doc) {
  return {std::move(key), {SettingType::numbers, lo, hi, 0, 0, {}, std::move(unit), std::move(doc)}, std::vector<double>{},
          [ref](const Target& t) -> SettingValue { return ref(t); },
          [ref](Target& t, const SettingValue& v) { ref(t) = std::get<std::vector<double>>(v); }};
}

template <class Target, class Ref>
Field<Target> text(std::string key, Ref ref, std::string paper, std::string doc) {
  return {std::move(key), {SettingType::text, 0, 0, 0, 0, {}, "", std::move(doc)}, std::move(paper),
          [ref](const Target& t) -> SettingValue { return ref(t); },
          [ref](Target& t, const SettingValue& v) { ref(t) = std::get<std::string>(v); }};
}

// An enum member, by the names its to_string / parse use.
template <class Target, class Ref, class Parse>
Field<Target> choice(std::string key, Ref ref, std::vector<std::string> names, Parse parse, std::string paper, std::string doc) {
  return {std::move(key), {SettingType::choice, 0, 0, 0, 0, std::move(names), "", std::move(doc)}, std::move(paper),
          [ref](const Target& t) -> SettingValue { return std::string(ga::to_string(ref(t))); },
          [ref, parse](Target& t, const SettingValue& v) { ref(t) = parse(std::get<std::string>(v)); }};
}

// α, β, γ, μ, ρ of equation 2 (and the regularity term beyond it) in `section`.
template <class Target, class Weights>
void add_weights(std::vector<Field<Target>>& fields, const std::string& section, Weights weights, FitnessWeights paper) {
  const double big = 1e6;
  fields.push_back(number<Target>(section + ".alpha", [weights](auto& t) -> auto& { return weights(t).alpha; }, -big, big,
                                  paper.alpha, "", "weight of the distance down the slope, dY"));
  fields.push_back(number<Target>(section + ".beta", [weights](auto& t) -> auto& { return weights(t).beta; }, -big, big,
                                  paper.beta, "", "weight of the largest hip height change, |dZ|max"));
  fields.push_back(number<Target>(section + ".gamma", [weights](auto& t) -> auto& { return weights(t).gamma; }, -big, big,
                                  paper.gamma, "", "weight of the mean hip height change, <dZ>"));
  fields.push_back(number<Target>(section + ".mu", [weights](auto& t) -> auto& { return weights(t).mu; }, -big, big, paper.mu,
                                  "", "weight of the sideways drift, |dX|"));
  fields.push_back(number<Target>(section + ".rho", [weights](auto& t) -> auto& { return weights(t).rho; }, -big, big,
                                  paper.rho, "", "beyond the paper: weight of the step-period irregularity (0 = equation 2)"));
}

constexpr std::int64_t many = 10000000;
using C = ExperimentConfig;

std::vector<ConfigField> make_config_fields() {
  std::vector<ConfigField> f;
  // [walker]
  f.push_back(number<C>("walker.slope", [](auto& c) -> auto& { return c.problem.slope; }, -1.5, 1.5, 0.2974, "rad",
                        "as printed; its gravity vector (0.1, -0.5) implies 0.1974 (docs/model.md)"));
  f.push_back(number<C>("walker.gravity", [](auto& c) -> auto& { return c.problem.gravity; }, 1e-9, 1e9, 0.5099, "",
                        "|g|, the paper's units"));
  f.push_back(boolean<C>("walker.evolve_push", [](auto& c) -> auto& { return c.problem.evolve_push; }, false,
                         "true: the initial push (rad/s about the front foot) is a 12th gene, range [0, push_max]"));
  f.push_back(number<C>("walker.initial_push", [](auto& c) -> auto& { return c.problem.fixed_push; }, 0.0, push_gene.hi, 0.0,
                        "rad/s", "the push when it is not evolved"));
  f.push_back(number<C>("walker.push_max", [](auto& c) -> auto& { return c.problem.push_max; }, 0.0, push_gene.hi,
                        push_gene.hi, "rad/s", "the evolved push's upper bound"));
  f.push_back(numbers<C>("walker.slope_offsets", [](auto& c) -> auto& { return c.problem.slope_offsets; }, -0.5, 0.5, "rad",
                         "simulate each genome at slope + each offset; fitness = their mean, steps = the fewest"));
  f.back().paper = std::vector<double>{0.0};
  f.push_back(number<C>("walker.theta_max", [](auto& c) -> auto& { return c.problem.theta_max; }, theta_gene.hi, 1.5,
                        theta_gene.hi, "rad", "theta's upper bound (footnote 6: \"this range is too small\")"));
  f.push_back({"walker.start_from",
               {SettingType::walker_files, 0, 0, 0, 0, {}, "",
                "generation 0 = these walkers and mutated clones of them in turn (paths relative to this file; their "
                "slopes are ignored)"},
               std::vector<StartWalker>{}, [](const C& c) -> SettingValue { return c.start_from; },
               [](C& c, const SettingValue& v) { c.start_from = std::get<std::vector<StartWalker>>(v); }});
  f.push_back(boolean<C>("walker.stance_knee_latch", [](auto& c) -> auto& { return c.problem.stance_knee_latch; }, false,
                         "hold the stance knee straight from its knee strike to the other heel strike"));
  f.push_back({"walker.fitness",
               {SettingType::choice, 0, 0, 0, 0, {"paper", "stability"}, "",
                "paper: equation 2 on the ODE walk; stability: the gait's period-1 orbit in the exact model, "
                "counted once the ODE walker walks onto it (found, max |multiplier|, stable margin up the slope; "
                "docs/evolve.md)"},
               std::string("paper"),
               [](const C& c) -> SettingValue {
                 return std::string(c.problem.fitness == FitnessMode::stability ? "stability" : "paper");
               },
               [](C& c, const SettingValue& v) {
                 c.problem.fitness = std::get<std::string>(v) == "stability" ? FitnessMode::stability : FitnessMode::paper;
               }});
  // [sim]
  f.push_back(number<C>("sim.dt", [](auto& c) -> auto& { return c.problem.sim.dt; }, min_dt, max_dt, 0.005, "time units",
                        "integration step of GA evaluations; winners are re-checked at robustness.second_dt"));
  f.push_back(boolean<C>("sim.locate_impacts", [](auto& c) -> auto& { return c.problem.sim.locate_impacts; }, true,
                         "bisect steps so impacts start at ~zero penetration (docs/model.md)"));
  f.push_back(boolean<C>("sim.align_steps_to_impacts", [](auto& c) -> auto& { return c.problem.sim.align_steps_to_impacts; },
                         true, "after a located impact, full steps start at the impact (docs/model.md)"));
  f.push_back(boolean<C>("sim.impact_steps", [](auto& c) -> auto& { return c.problem.sim.impact_steps; }, true,
                         "each located impact gets its own impulse step at its instant (docs/model.md)"));
  f.push_back(boolean<C>("sim.persistent_contacts", [](auto& c) -> auto& { return c.problem.sim.persistent_contacts; },
                         true, "resting feet and knees keep their contact and stop every step (docs/model.md)"));
  f.push_back(number<C>("sim.coulomb_friction", [](auto& c) -> auto& { return c.problem.sim.coulomb_friction; }, 0.0, 1e9,
                        1000.0, "", "feet on the ground: Coulomb's coefficient mu, 0 = unbounded friction (docs/model.md)"));
  f.push_back(number<C>("sim.fall_fraction", [](auto& c) -> auto& { return c.problem.sim.fall_fraction; }, 0.0, 1.0, 0.7, "",
                        "fell: hip below this fraction of its start height"));
  f.push_back(number<C>("sim.hip_rise_limit", [](auto& c) -> auto& { return c.problem.sim.hip_rise_limit; }, 1.0, 100.0, 1.5,
                        "", "blew up: hip above this multiple of its start height (section 5.2's limit)"));
  f.push_back(number<C>("sim.stall_time", [](auto& c) -> auto& { return c.problem.sim.stall_time; }, 0.0, 1e6, 15.0,
                        "time units", "stalled: no heel strike for this long"));
  f.push_back(number<C>("sim.min_step_fraction", [](auto& c) -> auto& { return c.problem.sim.min_step_fraction; }, 0.0, 2.0,
                        0.1, "leg lengths", "a heel strike counts when the foot lands this far ahead"));
  f.push_back(boolean<C>("sim.box_contact_is_fall", [](auto& c) -> auto& { return c.problem.sim.box_contact_is_fall; }, false,
                         "a thigh or shank box touching the ground counts as a fall"));
  // [ga]
  f.push_back(integer<C>("ga.population", [](auto& c) -> auto& { return c.ga.population; }, 2, 100000, 100, "",
                         "individuals per generation"));
  f.push_back(integer<C>("ga.generations", [](auto& c) -> auto& { return c.ga.generations; }, 0, many, 300, "",
                         "generations after the initial population, all stages together"));
  f.push_back(integer<C>("ga.seed", [](auto& c) -> auto& { return c.seed; }, 0, std::numeric_limits<std::int64_t>::max(), 1,
                         "", "the run's one random seed: same config and seed, same run"));
  f.push_back(integer<C>("ga.threads", [](auto& c) -> auto& { return c.threads; }, 0, 1024, 0, "",
                         "evaluation threads, 0 = all cores; results do not depend on it"));
  f.push_back(number<C>("ga.tournament_win_probability", [](auto& c) -> auto& { return c.ga.tournament_win_probability; }, 0,
                        1, 0.8, "", "section 5: the fitter of two random individuals is a parent with this probability"));
  f.push_back(number<C>("ga.crossover_probability", [](auto& c) -> auto& { return c.ga.crossover_probability; }, 0, 1, 0.3, "",
                        "parents exchange segments with this probability"));
  f.push_back(integer<C>("ga.crossover_points", [](auto& c) -> auto& { return c.ga.crossover_points; }, 1, 64, 2, "",
                         "cut points of a crossover"));
  f.push_back(number<C>("ga.individual_mutation_probability",
                        [](auto& c) -> auto& { return c.ga.individual_mutation_probability; }, 0, 1, 1.0, "",
                        "a child is considered for mutation with this probability"));
  f.push_back(number<C>("ga.gene_mutation_probability", [](auto& c) -> auto& { return c.ga.gene_mutation_probability; }, 0, 1,
                        0.1, "", "each gene of a considered child mutates with this probability"));
  f.push_back(number<C>("ga.mutation_rate", [](auto& c) -> auto& { return c.ga.mutation_rate; }, 0, 10, 0.1, "",
                        "a mutation step is this fraction of the scale"));
  f.push_back(choice<C>("ga.mutation_scale", [](auto& c) -> auto& { return c.ga.mutation_scale; }, {"range", "value"},
                        ga::parse_mutation_scale, "range", "the gene's range or its value (docs/ga.md)"));
  f.push_back(choice<C>("ga.mutation_step", [](auto& c) -> auto& { return c.ga.mutation_step; }, {"uniform", "fixed"},
                        ga::parse_mutation_step, "uniform", "uniform in [-s, s], or exactly +-s"));
  f.push_back(choice<C>("ga.bounds_handling", [](auto& c) -> auto& { return c.ga.bounds_handling; }, {"clamp", "reflect"},
                        ga::parse_bounds_handling, "clamp", "a gene mutated out of its range is clamped or reflected"));
  f.push_back(integer<C>("ga.elitism", [](auto& c) -> auto& { return c.ga.elitism; }, 0, 100000, 1, "",
                         "the paper is silent; the best this many pass unchanged"));
  f.push_back(boolean<C>("ga.speculate", [](auto& c) -> auto& { return c.ga.speculate; }, true,
                         "evaluate the next generation's children on idle threads early; results do not depend on it"));
  // [curriculum]
  f.push_back(numbers<C>("curriculum.slopes", [](auto& c) -> auto& { return c.curriculum.slopes; }, -1.5, 1.5, "rad",
                         "evolve at each slope in turn (empty = off)"));
  f.push_back(numbers<C>("curriculum.push_max", [](auto& c) -> auto& { return c.curriculum.push_max; }, 0.0, push_gene.hi,
                         "rad/s", "the evolved push's upper bound at each slope (empty = walker.push_max)"));
  f.push_back(numbers<C>("curriculum.theta_max", [](auto& c) -> auto& { return c.curriculum.theta_max; }, theta_gene.hi,
                         1.5, "rad", "theta's upper bound at each slope (empty = walker.theta_max)"));
  f.push_back(integer<C>("curriculum.generations_per_slope", [](auto& c) -> auto& { return c.curriculum.generations_per_slope; },
                         1, many, 20, "", "give up at a slope after this many generations"));
  f.push_back(integer<C>("curriculum.advance_steps", [](auto& c) -> auto& { return c.curriculum.advance_steps; }, 1, many, 100,
                         "steps", "the best walker's steps that count as walking at a slope"));
  f.push_back(boolean<C>("curriculum.advance_robust", [](auto& c) -> auto& { return c.curriculum.advance_robust; }, false,
                         "... and only once one of the best passes the robustness check"));
  // [refine]
  f.push_back(integer<C>("refine.generations", [](auto& c) -> auto& { return c.refine.generations; }, 0, many, 0, "",
                         "generations of the paper's final step, 0 = skip it"));
  f.push_back(number<C>("refine.max_time", [](auto& c) -> auto& { return c.refine.max_time; }, 1e-3, 1e7, 60.0, "time units",
                        "simulated time of an evaluation"));
  add_weights(f, "refine", [](auto& c) -> auto& { return c.refine.weights; }, {0.0, 0.0, 1.0, 0.0, 0.0});
  // [goal]
  f.push_back(integer<C>("goal.steps", [](auto& c) -> auto& { return c.goal_steps; }, 0, many, 0, "steps",
                         "stop the GA once its best walker walks this many steps (0 = run every generation)"));
  // [robustness]
  f.push_back(integer<C>("robustness.required_steps", [](auto& c) -> auto& { return c.robustness.required_steps; }, 1, many,
                         100, "steps", "a robust walker walks this far nominally and in every variant"));
  f.push_back(number<C>("robustness.gene_tolerance", [](auto& c) -> auto& { return c.robustness.gene_tolerance; }, 0, 0.5,
                        0.001, "", "variants with every gene x (1 +- this)"));
  f.push_back(number<C>("robustness.slope_tolerance", [](auto& c) -> auto& { return c.robustness.slope_tolerance; }, 0, 0.5,
                        0.0001, "rad", "variants with the slope +- this"));
  f.push_back(number<C>("robustness.second_dt", [](auto& c) -> auto& { return c.robustness.second_dt; }, min_dt, max_dt, 0.001,
                        "time units", "a variant at this integration step"));
  f.push_back(integer<C>("robustness.candidates", [](auto& c) -> auto& { return c.robustness_candidates; }, 1, 1000, 5, "",
                         "the best this many distinct genomes are checked, fittest first"));
  // [stability]
  f.push_back(integer<C>("stability.ode_steps", [](auto& c) -> auto& { return c.problem.stability.ode_steps; }, 1, 100000,
                         100, "steps", "the ODE walk from the start the score's orbit terms need complete (at sim's settings)"));
  f.push_back(integer<C>("stability.walk_steps", [](auto& c) -> auto& { return c.problem.stability.walk_steps; }, 1, 100000,
                         100, "steps", "the exact model's walk from the start (walker.fitness = \"stability\")"));
  f.push_back(number<C>("stability.settle_tolerance", [](auto& c) -> auto& { return c.problem.stability.settle_tolerance; }, 1e-12,
                        1, 1e-4, "section units", "each walk must end this close to its own orbit (nearest phase, max-norm)"));
  f.push_back(number<C>("stability.orbit_tolerance", [](auto& c) -> auto& { return c.problem.stability.orbit_tolerance; }, 1e-9,
                        10, 0.05, "section units",
                        "the ODE and exact orbits this close (nearest phase, max-norm)"));
  f.push_back(number<C>("stability.multiplier_tolerance", [](auto& c) -> auto& { return c.problem.stability.multiplier_tolerance; },
                        1e-9, 10, 0.15, "", "the ODE and exact orbits' max |multiplier| this close"));
  f.push_back(integer<C>("stability.max_period", [](auto& c) -> auto& { return c.problem.stability.max_period; }, 1, 16, 8, "",
                         "the longest gait period the walks' orbits are looked for with (the smallest k that repeats)"));
  f.push_back({"stability.period_rule",
               {SettingType::choice, 0, 0, 0, 0, {"smallest-repeat", "closest-lag"}, "",
                "the walk's period: the smallest k whose last cycle repeats, or the lag whose last section repeats "
                "most closely (with max_period 2 the rule before max_period, docs/evolve.md)"},
               std::string("smallest-repeat"),
               [](const C& c) -> SettingValue {
                 return std::string(c.problem.stability.period_rule == PeriodRule::closest_lag ? "closest-lag" : "smallest-repeat");
               },
               [](C& c, const SettingValue& v) {
                 c.problem.stability.period_rule =
                     std::get<std::string>(v) == "closest-lag" ? PeriodRule::closest_lag : PeriodRule::smallest_repeat;
               }});
  f.push_back(number<C>("stability.margin_step", [](auto& c) -> auto& { return c.problem.stability.margin_step; }, 1e-6, 0.5,
                        0.01, "rad", "slope step of the orbit's continuation up the slope"));
  f.push_back(integer<C>("stability.margin_steps", [](auto& c) -> auto& { return c.problem.stability.margin_steps; }, 0, 1000,
                         4, "", "continuation steps looked at (the stable margin is capped at their sum)"));
  // [certify]
  f.push_back(boolean<C>("certify.required", [](auto& c) -> auto& { return c.certify.required; }, false,
                         "a winner counts only when certified (periodic, stable, the same in the exact model and at "
                         "dt/2 and fd-step x10), on top of the robustness check"));
  return f;
}

using S = StageSettings;

std::vector<StageField> make_stage_fields() {
  std::vector<StageField> f;
  f.push_back(text<S>("stage.name", [](auto& s) -> auto& { return s.ga.name; }, "stage N", "shown in evolution.csv"));
  f.push_back(number<S>("stage.max_time", [](auto& s) -> auto& { return s.simulation.max_time; }, 0, 1e7, 60.0, "time units",
                        "simulated time of an evaluation in this stage"));
  f.push_back(integer<S>("stage.max_steps", [](auto& s) -> auto& { return s.simulation.max_steps; }, 0, many, 0, "steps",
                         "or a step limit (0 = none)"));
  add_weights(f, "stage", [](auto& s) -> auto& { return s.simulation.weights; }, FitnessWeights{});
  f.push_back(text<S>("stage.advance_metric", [](auto& s) -> auto& { return s.ga.advance_when.metric; }, "",
                      "advance when this metric (steps, distance, sim_time or fitness) ... (empty = never)"));
  f.push_back(choice<S>("stage.advance_statistic", [](auto& s) -> auto& { return s.ga.advance_when.statistic; },
                        {"mean", "max", "min", "of_best"}, ga::parse_statistic, "mean", "... of the population ..."));
  f.push_back(choice<S>("stage.advance_comparison", [](auto& s) -> auto& { return s.ga.advance_when.comparison; },
                        {"at_least", "at_most"}, ga::parse_comparison, "at_least", "... compares to ..."));
  f.push_back(number<S>("stage.advance_threshold", [](auto& s) -> auto& { return s.ga.advance_when.threshold; }, -1e300, 1e300,
                        0.0, "", "... this threshold"));
  f.push_back(integer<S>("stage.max_generations", [](auto& s) -> auto& { return s.ga.max_generations; }, 0, many, 0, "",
                         "also advance after this many generations here (0 = no limit)"));
  return f;
}

[[noreturn]] void fail(const std::string& key, const std::string& what) { throw SettingError("key '" + key + "' " + what); }

}  // namespace

const std::vector<ConfigSection>& config_sections() {
  static const std::vector<ConfigSection> sections{
      {"walker", "The walker, its slope and its genome (sections 2, 5.1)."},
      {"sim", "The simulation of every evaluation (docs/model.md)."},
      {"ga", "The genetic algorithm (section 5; docs/ga.md)."},
      {"stage",
       "Section 5.3: simulation time of about one step, then two, then about five times longer with a\n"
       "stricter gamma.  Equation 2: F = alpha*dY - beta*|dZ|max - gamma*<dZ> - mu*|dX| on the hip.\n"
       "Times as the paper gives them, in simulated time (a first step takes about 4-7 time units).\n"
       "A stage may also stop at a step count (max_steps); docs/evolve.md has what each reading gave."},
      {"curriculum",
       "Beyond the paper: a curriculum over slope (assets/configs/slope-curriculum.toml).  push_max and\n"
       "theta_max, when given, hold one bound per slope; genes above a lowered bound are clamped onto it."},
      {"refine", "Section 6, the final step: 20 clones of the best, 20 % mutated, fitness = mean hip displacement."},
      {"goal", "Stop early (beyond the paper)."},
      {"robustness",
       "A walker counts when it also walks with perturbed genes and slope, and at a second time step\n"
       "(docs/evolve.md)."},
      {"stability",
       "Beyond the paper, with walker.fitness = \"stability\": score = ODE steps/ode_steps + (all walked: exact\n"
       "steps/walk_steps) + (all walked, both settled on the same orbit: 1 + 2*max(0, 1 - max|multiplier|) +\n"
       "stable margin / (margin_step*margin_steps)); needs certify.required (docs/evolve.md)."},
      {"certify",
       "Beyond the paper: the winner of each phase (the run, each curriculum step, the final step) counts\n"
       "only when its gait is certified (docs/certify.md); pdw run certifies its walker either way."}};
  return sections;
}

const std::vector<ConfigField>& config_fields() {
  static const std::vector<ConfigField> fields = make_config_fields();
  return fields;
}

const std::vector<StageField>& stage_fields() {
  static const std::vector<StageField> fields = make_stage_fields();
  return fields;
}

const ConfigField* find_config_field(std::string_view key) {
  for (const auto& f : config_fields())
    if (f.key == key) return &f;
  return nullptr;
}

std::vector<StageSettings> stages_of(const ExperimentConfig& config) {
  std::vector<StageSettings> stages;
  for (std::size_t i = 0; i < config.ga.stages.size() && i < config.problem.stages.size(); ++i)
    stages.push_back({config.ga.stages[i], config.problem.stages[i]});
  return stages;
}

void set_stages(ExperimentConfig& config, const std::vector<StageSettings>& stages) {
  config.ga.stages.clear();
  config.problem.stages.clear();
  for (std::size_t i = 0; i < stages.size(); ++i) {
    config.ga.stages.push_back(stages[i].ga);
    config.ga.stages.back().parameter = static_cast<int>(i);
    config.problem.stages.push_back(stages[i].simulation);
  }
}

StageSettings default_stage(std::size_t index) {
  StageSettings s;
  for (const auto& f : stage_fields()) f.set(s, f.paper);
  s.ga.name = "stage " + std::to_string(index + 1);
  s.ga.parameter = static_cast<int>(index);
  return s;
}

void validate(const ExperimentConfig& c) {
  if (c.problem.slope_offsets.empty()) fail("walker.slope_offsets", "must hold at least one offset, e.g. [0.0]");
  if (c.ga.stages.empty() || c.ga.stages.size() != c.problem.stages.size())
    fail("stage", "must be a non-empty array of tables [[stage]]");
  for (std::size_t i = 0; i < c.problem.stages.size(); ++i)
    if (c.problem.stages[i].max_time == 0 && c.problem.stages[i].max_steps == 0)
      fail("stage[" + std::to_string(i) + "].max_time", "and max_steps are both 0: evaluations would never end");
  const auto& cur = c.curriculum;
  for (const auto& [key, bounds] : {std::pair{"push_max", &cur.push_max}, std::pair{"theta_max", &cur.theta_max}})
    if (!bounds->empty() && bounds->size() != cur.slopes.size())
      fail(std::string("curriculum.") + key, "has " + std::to_string(bounds->size()) + " entries, expected one per slope (" +
                                                 std::to_string(cur.slopes.size()) + ")");
  if (!cur.push_max.empty() && !c.problem.evolve_push)
    fail("curriculum.push_max", "needs walker.evolve_push = true (it bounds the evolved push)");
  if (c.problem.fitness == FitnessMode::stability && !c.certify.required)
    fail("walker.fitness", "= \"stability\" needs certify.required = true: the score's multipliers are the exact "
                           "model's, and a winner counts only once the ODE walker's agree (docs/evolve.md)");
  try {
    ga::validate(c.ga);
  } catch (const std::invalid_argument& e) {
    throw SettingError(e.what());
  }
}

void set_from_flag(ExperimentConfig& config, std::string_view key, const std::string& flag, std::string_view text) {
  const ConfigField* f = find_config_field(key);
  if (!f) throw std::logic_error("no config field '" + std::string(key) + "'");
  f->set(config, f->setting.parse(text, flag));
}

}  // namespace pdw::evolve
