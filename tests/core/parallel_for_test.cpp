#include "core/parallel_for.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

TEST(ParallelFor, EveryJobRunsOnceIntoItsOwnSlot) {
  for (std::size_t threads : {1u, 2u, 5u}) {
    std::vector<int> runs(100, 0);
    pdw::parallel_for(runs.size(), threads, [&](std::size_t i) { runs[i] += static_cast<int>(i) + 1; });
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i], static_cast<int>(i) + 1) << threads << " threads";
  }
}

TEST(ParallelFor, UsesMoreThanOneThreadWhenAsked) {
  std::mutex m;
  std::set<std::thread::id> seen;
  // Each job waits until two threads have been seen (or gives up), so one thread cannot take them all.
  pdw::parallel_for(2, 2, [&](std::size_t) {
    {
      std::lock_guard lock(m);
      seen.insert(std::this_thread::get_id());
    }
    for (int i = 0; i < 2000; ++i) {
      {
        std::lock_guard lock(m);
        if (seen.size() == 2) return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  EXPECT_EQ(seen.size(), 2u);
}

TEST(ParallelFor, RethrowsTheLowestIndexFailureAfterEveryJobRan) {
  std::vector<int> ran(10, 0);
  try {
    pdw::parallel_for(ran.size(), 2, [&](std::size_t i) {
      ran[i] = 1;
      if (i == 3 || i == 7) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 3");
  }
  for (int r : ran) EXPECT_EQ(r, 1);
}

TEST(ParallelFor, NoJobsIsFine) {
  pdw::parallel_for(0, 2, [](std::size_t) { FAIL(); });
}

}  // namespace
