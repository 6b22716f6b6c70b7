#include "core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

TEST(ThreadPool, EveryJobRunsOnceIntoItsOwnSlot) {
  for (std::size_t threads : {1u, 2u, 5u}) {
    pdw::ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int batch = 0; batch < 3; ++batch) {  // a pool runs batch after batch
      std::vector<int> runs(100, 0);
      pool.run(runs.size(), [&](std::size_t i) { runs[i] += static_cast<int>(i) + 1; });
      for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i], static_cast<int>(i) + 1) << threads << " threads";
    }
  }
}

TEST(ThreadPool, OneThreadStartsTheJobsInTheOrderGiven) {
  pdw::ThreadPool pool(1);
  const std::vector<std::size_t> order{3, 0, 2, 1};
  std::vector<std::size_t> started;
  pool.run(order, [&](std::size_t i) { started.push_back(i); });
  EXPECT_EQ(started, order);
}

TEST(ThreadPool, UsesMoreThanOneThreadWhenAsked) {
  pdw::ThreadPool pool(2);
  std::mutex m;
  std::set<std::thread::id> seen;
  // Each job waits until two threads have been seen (or gives up), so one thread cannot take them all.
  pool.run(2, [&](std::size_t) {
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

TEST(ThreadPool, RethrowsTheLowestIndexFailureAfterEveryJobRan) {
  pdw::ThreadPool pool(2);
  std::vector<int> ran(10, 0);
  try {
    pool.run(ran.size(), [&](std::size_t i) {
      ran[i] = 1;
      if (i == 3 || i == 7) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 3");
  }
  for (int r : ran) EXPECT_EQ(r, 1);
}

TEST(ThreadPool, NoJobsIsFine) {
  pdw::ThreadPool pool(2);
  pool.run(0, [](std::size_t) { FAIL(); });
}

TEST(ThreadPool, EachWorkerPreparesOnceAndFinishesWhenThePoolGoes) {
  std::atomic<int> prepared{0}, finished{0};
  {
    pdw::ThreadPool pool(3, {[&] { ++prepared; }, [&] { ++finished; }});
    EXPECT_EQ(prepared.load(), 3);
    pool.run(10, [](std::size_t) {});
    EXPECT_EQ(finished.load(), 0);
  }
  EXPECT_EQ(prepared.load(), 3);
  EXPECT_EQ(finished.load(), 3);
}

TEST(ThreadPool, AFailedPrepareStopsThePoolWithItsMessage) {
  try {
    pdw::ThreadPool pool(2, {[] { throw std::runtime_error("no engine"); }, {}});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no engine");
  }
}

}  // namespace
