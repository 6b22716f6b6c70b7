#include "ga/thread_evaluator.hpp"

#include <algorithm>
#include <bit>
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
    guessed_.clear();
  }
  work_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadEvaluator::discard_speculation() {
  std::lock_guard lock(mutex_);
  guessed_.clear();
}

ThreadEvaluator::SpeculationCounts ThreadEvaluator::speculation() const {
  std::lock_guard lock(mutex_);
  return counts_;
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

ThreadEvaluator::Key ThreadEvaluator::key_of(const EvaluationContext& context, const std::vector<double>& genes) {
  Key k{context.stage, context.parameter, {}};
  k.bits.reserve(genes.size());
  for (double g : genes) k.bits.push_back(std::bit_cast<std::uint64_t>(g));
  return k;
}

void ThreadEvaluator::run_batch(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                                std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead* next) {
  std::unique_lock lock(mutex_);
  batch_ = Batch{genomes, context, out, {}, genomes.size(), std::vector<std::exception_ptr>(genomes.size()), next, {}, {}};
  // Take what the last batch's guesses hold for this one; drop the rest.
  std::vector<std::size_t> found;
  for (std::size_t i : order) {
    const auto it = guessed_.find(key_of(context, *genomes[i]));
    if (it == guessed_.end() || it->second->status == Guessed::Status::queued) {
      batch_.queue.push_back(i);
    } else if (it->second->status == Guessed::Status::done) {
      out[i] = it->second->result;
      ++counts_.used;
      found.push_back(i);
    } else {
      it->second->waiting.push_back(i);  // its worker hands the result over
    }
  }
  guessed_.clear();
  if (next) {
    batch_.pieces_needing.resize(genomes.size());
    batch_.missing.resize(next->pieces());
    for (std::size_t p = 0; p < next->pieces(); ++p) {
      batch_.missing[p] = next->needs(p).size();
      for (std::size_t j : next->needs(p)) batch_.pieces_needing.at(j).push_back(p);
    }
    for (std::size_t p = 0; p < next->pieces(); ++p)
      if (batch_.missing[p] == 0) guess(p);
  }
  for (std::size_t i : found) job_done(i);
  work_.notify_all();
  done_.wait(lock, [&] { return batch_.remaining == 0; });
  const std::vector<std::exception_ptr> errors = std::move(batch_.errors);
  batch_ = Batch{};
  lock.unlock();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// Under the mutex: job's result is in out[job].
void ThreadEvaluator::job_done(std::size_t job) {
  if (batch_.next)
    for (std::size_t p : batch_.pieces_needing[job])
      if (--batch_.missing[p] == 0) guess(p);
  if (--batch_.remaining == 0) done_.notify_all();
}

// Under the mutex: queues the piece's guesses.  Speculation is only ever a help: a piece that cannot
// say what it guesses guesses nothing.
void ThreadEvaluator::guess(std::size_t piece) {
  std::vector<Guess> guesses;
  try {
    guesses = batch_.next->guesses(piece, batch_.out);
  } catch (...) {
    return;
  }
  const EvaluationContext context = batch_.next->context();
  for (Guess& g : guesses) {
    Key key = key_of(context, g.genes);
    if (guessed_.contains(key)) continue;
    auto entry = std::make_shared<Guessed>();
    entry->key = key;
    entry->genes = std::move(g.genes);
    entry->context = context;
    entry->cost = g.cost;
    guessed_.emplace(std::move(key), std::move(entry));
  }
  if (!guesses.empty()) work_.notify_all();
}

// Under the mutex: the costliest guess not started, if any.
std::shared_ptr<ThreadEvaluator::Guessed> ThreadEvaluator::next_guess() const {
  std::shared_ptr<Guessed> best;
  for (const auto& [key, g] : guessed_)
    if (g->status == Guessed::Status::queued && (!best || g->cost > best->cost)) best = g;
  return best;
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
    work_.wait(lock, [&] { return stopping_ || !batch_.queue.empty() || next_guess(); });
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
  const std::shared_ptr<Guessed> g = next_guess();
  g->status = Guessed::Status::running;
  lock.unlock();
  std::optional<Evaluation> result;
  try {
    result = checked_(g->genes, g->context);
  } catch (...) {
    // Left to the batch that asks for this genome, which evaluates it itself and reports the error.
  }
  lock.lock();
  ++counts_.evaluated;
  if (!result) {
    const auto it = guessed_.find(g->key);
    if (it != guessed_.end() && it->second == g) guessed_.erase(it);
    for (std::size_t i : g->waiting) batch_.queue.push_back(i);
    if (!g->waiting.empty()) work_.notify_all();
    return;
  }
  g->result = std::move(*result);
  g->status = Guessed::Status::done;
  for (std::size_t i : g->waiting) {
    batch_.out[i] = g->result;
    ++counts_.used;
    job_done(i);
  }
  g->waiting.clear();
}

}  // namespace pdw::ga
