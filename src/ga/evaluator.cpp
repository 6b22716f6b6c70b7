#include "ga/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pdw::ga {

void Evaluator::evaluate(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                         std::span<Evaluation> out, std::span<const double> cost, const Lookahead* next) {
  if (genomes.size() != out.size())
    throw std::invalid_argument("Evaluator::evaluate: " + std::to_string(genomes.size()) + " genomes but " +
                                std::to_string(out.size()) + " result slots");
  if (!cost.empty() && cost.size() != genomes.size())
    throw std::invalid_argument("Evaluator::evaluate: " + std::to_string(genomes.size()) + " genomes but " +
                                std::to_string(cost.size()) + " cost hints");
  if (genomes.empty()) return;
  std::vector<std::size_t> order(genomes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!cost.empty()) {  // longest first (LPT): the batch ends with short jobs on every worker
    std::vector<double> key(cost.begin(), cost.end());
    for (double& k : key)
      if (std::isnan(k)) k = -std::numeric_limits<double>::infinity();  // keep the order strict-weak
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] > key[b]; });
  }
  if (next)
    run_looking_ahead(genomes, context, out, order, *next);
  else
    run(genomes, context, out, order);
}

CheckedEvaluation::CheckedEvaluation(const Problem& problem)
    : problem_(problem),
      metric_count_(problem.metric_names().size()),
      outcome_count_(static_cast<int>(problem.outcome_names().size())) {}

Evaluation CheckedEvaluation::operator()(std::span<const double> genes, const EvaluationContext& context) const {
  try {
    Evaluation e = problem_.evaluate(genes, context);
    if (e.metrics.size() == metric_count_ && e.outcome >= 0 && e.outcome < outcome_count_) return e;
  } catch (...) {
  }
  return {0.0, std::vector<double>(metric_count_, std::nan("")), outcome_count_, true};
}

}  // namespace pdw::ga
