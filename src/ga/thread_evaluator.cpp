#include "ga/thread_evaluator.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/thread_pool.hpp"  // failure_of

namespace pdw::ga {

ThreadEvaluator::ThreadEvaluator(const Problem& problem, std::size_t threads) : Evaluator(problem), checked_(problem) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(threads);
  for (std::size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return prepared_ == workers_.size(); });
  if (prepare_error_.empty()) return;
  const std::string message = prepare_error_;
  stopping_ = true;
  lock.unlock();
  work_.notify_all();
  for (auto& w : workers_) w.join();
  throw std::runtime_error("Evaluator: prepare_thread() failed on a worker thread: " + message);
}

ThreadEvaluator::~ThreadEvaluator() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    book_.discard();
  }
  work_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadEvaluator::discard_speculation() {
  std::lock_guard lock(mutex_);
  book_.discard();
}

ThreadEvaluator::SpeculationCounts ThreadEvaluator::speculation() const {
  std::lock_guard lock(mutex_);
  return book_.counts();
}

void ThreadEvaluator::run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                          std::span<Evaluation> out, std::span<const std::size_t> order) {
  run_batch(genomes, context, out, order, nullptr);
}

void ThreadEvaluator::run_looking_ahead(std::span<const std::vector<double>* const> genomes,
                                        const EvaluationContext& context, std::span<Evaluation> out,
                                        std::span<const std::size_t> order, const Lookahead& next) {
  run_batch(genomes, context, out, order, &next);
}

void ThreadEvaluator::run_batch(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                                std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead* next) {
  std::unique_lock lock(mutex_);
  batch_ = Batch{genomes, context, out, book_.begin(genomes, context, out, order, next),
                 std::vector<std::exception_ptr>(genomes.size())};
  work_.notify_all();
  done_.wait(lock, [&] { return book_.remaining() == 0; });
  book_.end();
  const std::vector<std::exception_ptr> errors = std::move(batch_.errors);
  batch_ = Batch{};
  lock.unlock();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// Under the mutex: job's result is in out[job].
void ThreadEvaluator::job_done(std::size_t job) {
  book_.job_done(job);
  notify_progress();
}

// Under the mutex, after the book moved: wakes whoever it concerns.
void ThreadEvaluator::notify_progress() {
  if (book_.remaining() == 0) done_.notify_all();
  if (book_.has_queued_guess()) work_.notify_all();
}

bool ThreadEvaluator::prepare_worker() {
  const std::string error = failure_of([this] { problem().prepare_thread(); });
  std::lock_guard lock(mutex_);
  if (!error.empty() && prepare_error_.empty()) prepare_error_ = error;
  if (!error.empty()) stopping_ = true;  // the constructor joins the workers and throws
  ++prepared_;
  done_.notify_all();
  return error.empty();
}

void ThreadEvaluator::work() {
  if (!prepare_worker()) return;
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [&] { return stopping_ || !batch_.queue.empty() || book_.has_queued_guess(); });
    if (stopping_) break;
    if (!batch_.queue.empty())
      evaluate_job(lock);
    else
      evaluate_guess(lock);
  }
  lock.unlock();
  try {
    problem().finish_thread();
  } catch (...) {
    // Nothing to report to: the evaluator is going away.
  }
}

// Called and returns under the lock; evaluates outside it.
void ThreadEvaluator::evaluate_job(std::unique_lock<std::mutex>& lock) {
  const std::size_t i = batch_.queue.front();
  batch_.queue.pop_front();
  const std::vector<double>& genes = *batch_.genomes[i];
  const EvaluationContext context = batch_.context;
  Evaluation& slot = batch_.out[i];
  std::exception_ptr error;
  lock.unlock();
  try {
    slot = checked_(genes, context);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  if (error) batch_.errors[i] = error;
  job_done(i);
}

// Called and returns under the lock; evaluates outside it.
void ThreadEvaluator::evaluate_guess(std::unique_lock<std::mutex>& lock) {
  const GuessTicket g = book_.take_guess();
  lock.unlock();
  std::optional<Evaluation> result;
  try {
    result = checked_(g->genes, g->context);
  } catch (...) {
    // The book leaves it to the batch that asks for this genome, which reports the error.
  }
  lock.lock();
  const std::vector<std::size_t> mine = book_.guess_done(g, std::move(result));
  batch_.queue.insert(batch_.queue.end(), mine.begin(), mine.end());
  if (!mine.empty()) work_.notify_all();
  notify_progress();
}

}  // namespace pdw::ga
