#include "ga/settings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/number_text.hpp"

namespace pdw::ga {

GaSettings refinement_settings(int stage_parameter, std::size_t generations) {
  GaSettings s;
  s.population = 20;
  s.generations = generations;
  s.crossover_probability = 0.3;
  s.individual_mutation_probability = 0.2;
  s.gene_mutation_probability = 0.1;
  s.mutation_rate = 0.1;
  s.mutation_scale = MutationScale::value;
  s.stages = {Stage{"refine", stage_parameter, {}, 0}};
  return s;
}

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& value, const std::string& expected) {
  throw std::invalid_argument("GA settings: " + field + " = " + value + ", expected " + expected);
}

void check_probability(const std::string& field, double p) {
  if (!(p >= 0.0 && p <= 1.0)) bad(field, exact_text(p), "a probability in [0, 1]");
}

template <class E, std::size_t N>
E parse_enum(std::string_view what, std::string_view s, const std::array<E, N>& values) {
  for (E v : values)
    if (to_string(v) == s) return v;
  std::string expected;
  for (E v : values) expected += (expected.empty() ? "" : ", ") + std::string(to_string(v));
  throw std::invalid_argument("GA settings: " + std::string(what) + " = '" + std::string(s) +
                              "', expected one of " + expected);
}

}  // namespace

void validate(const GaSettings& s) {
  if (s.population < 2) bad("population", std::to_string(s.population), "at least 2");
  check_probability("tournament_win_probability", s.tournament_win_probability);
  check_probability("crossover_probability", s.crossover_probability);
  check_probability("individual_mutation_probability", s.individual_mutation_probability);
  check_probability("gene_mutation_probability", s.gene_mutation_probability);
  if (s.crossover_points < 1) bad("crossover_points", std::to_string(s.crossover_points), "at least 1");
  if (!(s.mutation_rate >= 0.0 && std::isfinite(s.mutation_rate)))
    bad("mutation_rate", exact_text(s.mutation_rate), "a finite number >= 0");
  if (s.elitism >= s.population)
    bad("elitism", std::to_string(s.elitism), "fewer than population (" + std::to_string(s.population) + ")");
  if (std::isnan(s.worst_fitness) || s.worst_fitness == std::numeric_limits<double>::infinity())
    bad("worst_fitness", exact_text(s.worst_fitness), "a number below any real fitness (-inf allowed)");
  if (s.stages.empty()) bad("stages", "[]", "at least one stage");
  for (std::size_t i = 0; i < s.stages.size(); ++i) {
    const auto& c = s.stages[i].advance_when;
    if (!c.metric.empty() && std::isnan(c.threshold))
      bad("stages[" + std::to_string(i) + "].advance_when.threshold", "nan", "a number");
  }
}

void validate(const GaSettings& s, const Problem& problem) {
  validate(s);
  const auto names = problem.metric_names();
  for (std::size_t i = 0; i < s.stages.size(); ++i) {
    const auto& m = s.stages[i].advance_when.metric;
    if (m.empty() || m == "fitness") continue;
    if (std::find(names.begin(), names.end(), m) == names.end()) {
      std::string known = "fitness";
      for (const auto& n : names) known += ", " + n;
      bad("stages[" + std::to_string(i) + "].advance_when.metric", "'" + m + "'", "one of " + known);
    }
  }
  const Bounds b = problem.bounds();
  const std::size_t d = problem.dimension();
  if (d == 0) throw std::invalid_argument("GA problem: dimension is 0");
  if (b.lo.size() != d || b.hi.size() != d)
    throw std::invalid_argument("GA problem: bounds have " + std::to_string(b.lo.size()) + "/" +
                                std::to_string(b.hi.size()) + " entries, expected dimension " +
                                std::to_string(d));
  for (std::size_t i = 0; i < d; ++i)
    if (!(std::isfinite(b.lo[i]) && std::isfinite(b.hi[i]) && b.lo[i] <= b.hi[i]))
      throw std::invalid_argument("GA problem: bounds of gene " + std::to_string(i) + " are [" +
                                  exact_text(b.lo[i]) + ", " + exact_text(b.hi[i]) + "], expected finite lo <= hi");
}

std::string_view to_string(MutationScale v) { return v == MutationScale::range ? "range" : "value"; }
std::string_view to_string(MutationStep v) { return v == MutationStep::uniform ? "uniform" : "fixed"; }
std::string_view to_string(BoundsHandling v) { return v == BoundsHandling::clamp ? "clamp" : "reflect"; }
std::string_view to_string(Comparison v) { return v == Comparison::at_least ? "at_least" : "at_most"; }
std::string_view to_string(Statistic v) {
  switch (v) {
    case Statistic::mean: return "mean";
    case Statistic::max: return "max";
    case Statistic::min: return "min";
    case Statistic::of_best: return "of_best";
  }
  return "?";
}

MutationScale parse_mutation_scale(std::string_view s) {
  return parse_enum("mutation_scale", s, std::array{MutationScale::range, MutationScale::value});
}
MutationStep parse_mutation_step(std::string_view s) {
  return parse_enum("mutation_step", s, std::array{MutationStep::uniform, MutationStep::fixed});
}
BoundsHandling parse_bounds_handling(std::string_view s) {
  return parse_enum("bounds_handling", s, std::array{BoundsHandling::clamp, BoundsHandling::reflect});
}
Statistic parse_statistic(std::string_view s) {
  return parse_enum("statistic", s, std::array{Statistic::mean, Statistic::max, Statistic::min, Statistic::of_best});
}
Comparison parse_comparison(std::string_view s) {
  return parse_enum("comparison", s, std::array{Comparison::at_least, Comparison::at_most});
}

}  // namespace pdw::ga
