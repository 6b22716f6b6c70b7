#include "ga/thread_evaluator.hpp"

#include <stdexcept>
#include <string>

namespace pdw::ga {
namespace {

ThreadPool start_pool(const Problem& problem, std::size_t threads) {
  try {
    return ThreadPool(threads, {[&problem] { problem.prepare_thread(); }, [&problem] { problem.finish_thread(); }});
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("Evaluator: prepare_thread() failed on a worker thread: ") + e.what());
  }
}

}  // namespace

ThreadEvaluator::ThreadEvaluator(const Problem& problem, std::size_t threads)
    : Evaluator(problem), checked_(problem), pool_(start_pool(problem, threads)) {}

void ThreadEvaluator::run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                          std::span<Evaluation> out, std::span<const std::size_t> order) {
  pool_.run(order, [&](std::size_t i) { out[i] = checked_(*genomes[i], context); });
}

}  // namespace pdw::ga
