#pragma once
// Evaluations one after another on a thread of its own: how the MPI master evaluates too while its
// main thread keeps handing out work (only that main thread calls MPI).  Jobs queue up in the order
// started (the MPI evaluator queues a second job or guess behind the one running) and
// their results come back in that order.  The thread runs problem.prepare_thread() when it starts
// and finish_thread() when it stops.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <cstddef>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ga/evaluator.hpp"

namespace pdw::mpi {

class LocalEvaluation {
 public:
  // Returns once the thread has prepared; throws std::runtime_error with its reason otherwise.
  explicit LocalEvaluation(const ga::Problem& problem);
  ~LocalEvaluation();
  LocalEvaluation(const LocalEvaluation&) = delete;
  LocalEvaluation& operator=(const LocalEvaluation&) = delete;

  // No job in hand: every job started has had its result taken.
  bool idle() const { return in_hand_ == 0; }
  // Queues `genes` (which must outlive the job) as job `index`.
  void start(std::size_t index, std::span<const double> genes, const ga::EvaluationContext& context);
  // The oldest job's (index, evaluation) once it is done, waiting at most `wait`; nothing if not
  // done yet.
  std::optional<std::pair<std::size_t, ga::Evaluation>> finished(std::chrono::microseconds wait);

 private:
  void work();

  const ga::Problem& problem_;
  ga::CheckedEvaluation evaluate_;
  std::mutex mutex_;
  std::condition_variable wake_;  // the thread: a job, or stop
  std::condition_variable done_;  // the caller: prepared, or the job's result
  bool prepared_ = false;
  std::string prepare_error_;
  bool stopping_ = false;
  std::size_t in_hand_ = 0;  // caller's view: jobs started whose result is not taken (caller's thread only)
  struct Job {
    std::size_t index;
    std::span<const double> genes;
    ga::EvaluationContext context;
  };
  std::deque<Job> jobs_;  // waiting for the thread
  std::deque<std::pair<std::size_t, ga::Evaluation>> results_;
  std::thread thread_;
};

}  // namespace pdw::mpi
