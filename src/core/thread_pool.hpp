#pragma once
// pdw's pool of threads for batch work: a fixed set of std::threads that runs batches of jobs.
// Each worker runs `prepare` once when it starts (a simulation thread's set-up) and `finish` when
// the pool goes.  A batch takes its jobs in the order given (longest first, say) as workers free up
// and returns when all are done.  Each job writes its own slot, so results never depend on the
// number of threads or on timing.  Used by the robustness check, the basin and the searches; the
// GA's ThreadEvaluator keeps threads of its own, which go on evaluating the next generation's
// children between batches.

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace pdw {

// Runs a worker's set-up; returns what it threw as a message ("" when it did not throw).
inline std::string failure_of(const std::function<void()>& prepare) {
  try {
    if (prepare) prepare();
  } catch (const std::exception& e) {
    return e.what()[0] ? e.what() : "an exception with no message";
  } catch (...) {
    return "a non-standard exception";
  }
  return {};
}

class ThreadPool {
 public:
  struct Hooks {
    std::function<void()> prepare;  // once in each worker, before its first job
    std::function<void()> finish;   // once in each worker as the pool is destroyed (must not throw)
  };

  // threads = 0 means std::thread::hardware_concurrency() (at least 1).  Returns once every
  // worker has run `prepare`; if one threw, stops the workers and throws std::runtime_error with
  // its message.
  explicit ThreadPool(std::size_t threads, Hooks hooks = {}) : hooks_(std::move(hooks)) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    workers_.reserve(threads);
    for (std::size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return prepared_ == workers_.size(); });
    if (!prepare_error_.empty()) {
      const std::string message = prepare_error_;
      lock.unlock();
      stop();
      throw std::runtime_error(message);
    }
  }
  ~ThreadPool() { stop(); }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t threads() const { return workers_.size(); }

  // job(order[0]), job(order[1]), … started in that order; `order` holds distinct indices.  After
  // every job ran, the lowest index's exception (if any job threw) is rethrown.  Not re-entrant.
  void run(std::span<const std::size_t> order, const std::function<void(std::size_t)>& job) {
    if (order.empty()) return;
    std::vector<std::exception_ptr> errors(*std::ranges::max_element(order) + 1);
    {
      std::unique_lock lock(mutex_);
      order_ = order;
      job_ = &job;
      errors_ = &errors;
      next_job_ = 0;
      busy_ = workers_.size();
      ++batch_;
      start_.notify_all();
      done_.wait(lock, [this] { return busy_ == 0; });
    }
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }
  // job(0) … job(n − 1), started in index order.
  void run(std::size_t n, const std::function<void(std::size_t)>& job) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    run(order, job);
  }

 private:
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    start_.notify_all();
    for (auto& w : workers_)
      if (w.joinable()) w.join();
  }

  void work() {
    const std::string error = failure_of(hooks_.prepare);
    {
      std::lock_guard lock(mutex_);
      if (!error.empty() && prepare_error_.empty()) prepare_error_ = error;
      ++prepared_;
    }
    done_.notify_all();
    if (!error.empty()) return;  // the constructor stops the pool and throws
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        start_.wait(lock, [&] { return stopping_ || batch_ != seen; });
        if (stopping_) break;
        seen = batch_;
      }
      run_jobs();
      {
        std::lock_guard lock(mutex_);
        if (--busy_ == 0) done_.notify_one();
      }
    }
    try {
      if (hooks_.finish) hooks_.finish();
    } catch (...) {
      // Nothing to report to: the pool is going away.
    }
  }

  void run_jobs() {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard lock(mutex_);
        if (next_job_ >= order_.size()) return;
        i = order_[next_job_++];
      }
      // Jobs cost ~ms each: a mutex per job is noise, and keeps the pool simple.
      try {
        (*job_)(i);
      } catch (...) {
        (*errors_)[i] = std::current_exception();
      }
    }
  }

  Hooks hooks_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  std::uint64_t batch_ = 0;  // incremented for each run() call
  bool stopping_ = false;
  std::size_t prepared_ = 0;   // workers done with prepare
  std::string prepare_error_;  // the first prepare failure
  std::size_t busy_ = 0;       // workers still in the current batch
  // The current batch (written by run() under the mutex before the batch starts).
  std::span<const std::size_t> order_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::vector<std::exception_ptr>* errors_ = nullptr;
  std::size_t next_job_ = 0;  // position in order_, guarded by mutex_
};

}  // namespace pdw
