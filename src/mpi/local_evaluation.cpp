#include "mpi/local_evaluation.hpp"

#include <stdexcept>

namespace pdw::mpi {

LocalEvaluation::LocalEvaluation(const ga::Problem& problem)
    : problem_(problem), evaluate_(problem), thread_([this] { work(); }) {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return prepared_; });
  if (!prepare_error_.empty()) {
    const std::string error = prepare_error_;
    lock.unlock();
    thread_.join();  // it returned after failing to prepare
    throw std::runtime_error(error);
  }
}

LocalEvaluation::~LocalEvaluation() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void LocalEvaluation::start(std::size_t index, std::span<const double> genes, const ga::EvaluationContext& context) {
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back({index, genes, context});
  }
  ++in_hand_;
  wake_.notify_one();
}

std::optional<std::pair<std::size_t, ga::Evaluation>> LocalEvaluation::finished(std::chrono::microseconds wait) {
  if (in_hand_ == 0) return std::nullopt;
  std::unique_lock lock(mutex_);
  if (!done_.wait_for(lock, wait, [&] { return !results_.empty(); })) return std::nullopt;
  auto r = std::move(results_.front());
  results_.pop_front();
  --in_hand_;
  return r;
}

void LocalEvaluation::work() {
  std::string error;
  try {
    problem_.prepare_thread();
  } catch (const std::exception& e) {
    error = e.what()[0] ? e.what() : "an exception with no message";
  } catch (...) {
    error = "a non-standard exception";
  }
  {
    std::lock_guard lock(mutex_);
    prepared_ = true;
    prepare_error_ = error.empty() ? "" : "MPI rank 0 could not prepare its evaluation thread: " + error;
  }
  done_.notify_one();
  if (!error.empty()) return;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (stopping_) break;
      job = jobs_.front();
      jobs_.pop_front();
    }
    ga::Evaluation e = evaluate_(job.genes, job.context);
    {
      std::lock_guard lock(mutex_);
      results_.emplace_back(job.index, std::move(e));
    }
    done_.notify_one();
  }
  try {
    problem_.finish_thread();
  } catch (...) {
    // Nothing to report to: the thread is going away.  A finish hook should not throw.
  }
}

}  // namespace pdw::mpi
