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

#include <compare>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "ga/evaluator.hpp"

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
  struct SpeculationCounts {
    std::uint64_t evaluated = 0;
    std::uint64_t used = 0;
  };
  SpeculationCounts speculation() const;

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
           std::span<Evaluation> out, std::span<const std::size_t> order) override;
  void run_looking_ahead(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                         std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead& next) override;

 private:
  // A guess is known by its context and its genes' bits.
  struct Key {
    std::size_t stage = 0;
    int parameter = 0;
    std::vector<std::uint64_t> bits;
    auto operator<=>(const Key&) const = default;
  };
  struct Guessed {
    Key key;
    std::vector<double> genes;
    EvaluationContext context;
    double cost = 0.0;
    enum class Status { queued, running, done } status = Status::queued;
    Evaluation result;
    std::vector<std::size_t> waiting;  // jobs of the current batch that take its result
  };
  // The batch run() is working on (set and cleared under the mutex).
  struct Batch {
    std::span<const std::vector<double>* const> genomes;
    EvaluationContext context;
    std::span<Evaluation> out;
    std::deque<std::size_t> queue;  // its own jobs not yet started, in start order
    std::size_t remaining = 0;      // jobs whose result is not in `out` yet
    std::vector<std::exception_ptr> errors;
    const Lookahead* next = nullptr;
    std::vector<std::vector<std::size_t>> pieces_needing;  // per job
    std::vector<std::size_t> missing;                      // per piece: needs not evaluated yet
  };

  void run_batch(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                 std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead* next);
  void work();
  bool prepare_worker();  // false: this worker's prepare_thread() threw
  void evaluate_job(std::unique_lock<std::mutex>& lock);
  void evaluate_guess(std::unique_lock<std::mutex>& lock);
  void job_done(std::size_t job);
  void guess(std::size_t piece);
  std::shared_ptr<Guessed> next_guess() const;
  static Key key_of(const EvaluationContext& context, const std::vector<double>& genes);

  CheckedEvaluation checked_;
  mutable std::mutex mutex_;
  std::condition_variable work_;   // a job or a guess to take, or stopping
  std::condition_variable done_;   // the batch is complete, or a worker prepared
  bool stopping_ = false;
  std::size_t prepared_ = 0;
  std::string prepare_error_;
  Batch batch_;
  std::map<Key, std::shared_ptr<Guessed>> guessed_;  // this batch's guesses (or the last one's)
  SpeculationCounts counts_;
  std::vector<std::thread> workers_;
};

}  // namespace pdw::ga
