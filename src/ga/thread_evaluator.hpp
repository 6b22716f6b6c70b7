#pragma once
// The Evaluator on pdw's thread pool (core/thread_pool.hpp).  Each worker calls
// problem.prepare_thread() once when it starts and finish_thread() when the ThreadEvaluator is
// destroyed.  Jobs are taken in the order the Evaluator gives (longest first) as threads free up.

#include <cstddef>
#include <span>
#include <vector>

#include "core/thread_pool.hpp"
#include "ga/evaluator.hpp"

namespace pdw::ga {

class ThreadEvaluator final : public Evaluator {
 public:
  // threads = 0 means std::thread::hardware_concurrency() (at least 1).  Returns once every
  // worker has run prepare_thread(); if one threw, stops the workers and throws
  // std::runtime_error with its message.
  ThreadEvaluator(const Problem& problem, std::size_t threads);

  std::size_t threads() const { return pool_.threads(); }

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
           std::span<Evaluation> out, std::span<const std::size_t> order) override;

 private:
  CheckedEvaluation checked_;
  ThreadPool pool_;
};

}  // namespace pdw::ga
