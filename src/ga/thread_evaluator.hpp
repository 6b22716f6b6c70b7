#pragma once
// The Evaluator on a pool of threads of its own.  Each worker calls problem.prepare_thread() once
// when it starts and finish_thread() when the ThreadEvaluator is destroyed.  Jobs are taken in the
// order the Evaluator gives (longest first) as threads free up.
//
// Given a Lookahead, it speculates: once a piece's needs are evaluated it asks for the piece's
// guesses and evaluates them on workers the batch leaves idle (the batch's own jobs always come
// first), also after evaluate() has returned, while the GA breeds and saves.  The next batch takes
// a finished guess's evaluation of the same genome bits under the same context, waits for one still
// running, and evaluates the rest itself; every guess it does not ask for is then dropped.  So at
// most one batch of guesses is kept, and no result depends on whether, when or where a guess ran:
// evaluate() is pure (problem.hpp).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "ga/evaluator.hpp"
#include "ga/guess_book.hpp"

namespace pdw::ga {

class ThreadEvaluator final : public Evaluator {
 public:
  // threads = 0 means std::thread::hardware_concurrency() (at least 1).  Returns once every
  // worker has run prepare_thread(); if one threw, stops the workers and throws
  // std::runtime_error with its message.
  ThreadEvaluator(const Problem& problem, std::size_t threads);
  // Drops the guesses not started and waits for the evaluations running (they cannot be cut short).
  ~ThreadEvaluator() override;

  std::size_t threads() const { return workers_.size(); }
  void discard_speculation() override;

  // Guesses evaluated so far, and how many batch jobs took their evaluation from one.
  using SpeculationCounts = GuessBook::Counts;
  SpeculationCounts speculation() const;

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
           std::span<Evaluation> out, std::span<const std::size_t> order) override;
  void run_looking_ahead(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                         std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead& next) override;

 private:
  // The batch run() is working on (set and cleared under the mutex).
  struct Batch {
    std::span<const std::vector<double>* const> genomes;
    EvaluationContext context;
    std::span<Evaluation> out;
    std::deque<std::size_t> queue;  // its own jobs not yet started, in start order
    std::vector<std::exception_ptr> errors;
  };

  void run_batch(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                 std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead* next);
  void work();
  bool prepare_worker();  // false: this worker's prepare_thread() threw
  void evaluate_job(std::unique_lock<std::mutex>& lock);
  void evaluate_guess(std::unique_lock<std::mutex>& lock);
  void job_done(std::size_t job);
  void notify_progress();

  CheckedEvaluation checked_;
  mutable std::mutex mutex_;
  std::condition_variable work_;   // a job or a guess to take, or stopping
  std::condition_variable done_;   // the batch is complete, or a worker prepared
  bool stopping_ = false;
  std::size_t prepared_ = 0;
  std::string prepare_error_;
  Batch batch_;
  GuessBook book_;
  std::vector<std::thread> workers_;
};

}  // namespace pdw::ga
