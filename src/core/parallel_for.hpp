#pragma once
// Runs job(0) … job(n − 1) on up to `threads` std::threads (0 = all cores) and returns when all
// are done.  Jobs start in index order, so list the longest first.  Each job writes its own slot,
// so results never depend on the thread count.  The lowest-index job's exception is rethrown.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace pdw {

inline void parallel_for(std::size_t n, std::size_t threads, const std::function<void(std::size_t)>& job) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();  // the calling thread is one of the workers
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace pdw
