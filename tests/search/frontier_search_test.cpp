// The multi-start search: each start draws from its own seed and runs on one thread, so the
// results are bit-identical on 1 and 2 threads and whatever was done before (resume); bad
// settings are errors naming the field.
#include <gtest/gtest.h>

#include "io/walker_file.hpp"
#include "search/frontier_search.hpp"

namespace {

using namespace pdw;

// A small search: 2 starts of 5 + 1 × 5 evaluations on a short ladder (0.11 .. 0.13), seeded at
// the from-rest record walker so that its evaluations walk (a uniform start falls at once and
// tests less: docs/frontier.md).
search::SearchSettings small() {
  search::SearchSettings s;
  s.starts = 2;
  s.population = 5;
  s.generations = 1;
  s.seeds = {io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/evolved-stability-rest-slope0.12.json").walker};
  s.objective.gait.walk_steps = 40;
  s.objective.slope_min = 0.11;
  s.objective.slope_max = 0.13;
  s.objective.bisections = 2;
  return s;
}

void expect_identical(const search::StartResult& a, const search::StartResult& b) {
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.genome, b.genome);  // bit for bit
  EXPECT_EQ(a.value.score, b.value.score);
  EXPECT_EQ(a.evaluations, b.evaluations);
  ASSERT_EQ(a.convergence.size(), b.convergence.size());
  for (std::size_t i = 0; i < a.convergence.size(); ++i) EXPECT_EQ(a.convergence[i].best_score, b.convergence[i].best_score);
}

TEST(FrontierSearch, OneAndTwoThreadsGiveTheSameStartsBitForBit) {
  search::SearchSettings s = small();
  s.threads = 1;
  const auto one = search::run_search(s, {}, {});
  s.threads = 2;
  int handed = 0;
  const auto two = search::run_search(s, {}, [&](const search::StartResult&) { ++handed; });
  EXPECT_EQ(handed, 2);
  ASSERT_EQ(one.size(), 2u);
  ASSERT_EQ(two.size(), 2u);
  for (std::size_t i = 0; i < one.size(); ++i) expect_identical(one[i], two[i]);
  // Each start is a CMA-ES run of its own: population 5, then one generation, then the champion again.
  EXPECT_EQ(one[0].evaluations, 5 + 5 + 1);
  EXPECT_EQ(one[0].convergence.size(), 2u);
  EXPECT_NE(one[0].seed, one[1].seed);
  // The seed walker is in every start's first population: each start is at least as good.
  for (const auto& r : one) EXPECT_GE(r.value.score, one[0].convergence[0].best_score - 1.0);
  for (const auto& r : one) EXPECT_TRUE(r.value.reached) << r.value.top.failure;
}

TEST(FrontierSearch, StartsAlreadyDoneAreKeptAndNotRunAgain) {
  const search::SearchSettings s = small();
  const auto all = search::run_search(s, {}, {});
  std::vector<int> ran;
  const auto resumed = search::run_search(s, {all[1]}, [&](const search::StartResult& r) { ran.push_back(r.start); });
  EXPECT_EQ(ran, std::vector<int>{0});
  for (std::size_t i = 0; i < all.size(); ++i) expect_identical(all[i], resumed[i]);
}

TEST(FrontierSearch, TheGenomeIsTheElevenGenesThenThePush) {
  search::SearchSettings s = small();
  EXPECT_EQ(search::gene_box(s).lower.size(), 11u);
  EXPECT_EQ(search::gene_box(s).upper[10], 0.6);  // θ widened as the shipped configs do
  s.with_push = true;
  const auto box = search::gene_box(s);
  ASSERT_EQ(box.lower.size(), 12u);
  EXPECT_EQ(box.upper[11], 0.6);
  std::vector<double> x = box.lower;
  x[11] = 0.25;
  EXPECT_EQ(search::walker_of(x, s).options.initial_push, 0.25);
  EXPECT_EQ(search::genome_of(search::walker_of(x, s), s), x);
  s.with_push = false;
  EXPECT_EQ(search::walker_of(std::vector<double>(box.lower.begin(), box.lower.end() - 1), s).options.initial_push, 0.0);
}

TEST(FrontierSearch, BadSettingsNameTheField) {
  const auto message = [](auto change) {
    search::SearchSettings s = small();
    change(s);
    try {
      search::validate(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([](auto& s) { s.population = 4; }),
            "frontier search: population = 4, expected 5..1000 (pagmo's CMA-ES needs at least 5)");
  EXPECT_EQ(message([](auto& s) { s.theta_max = 0.2; }), "frontier search: theta_max = 0.2, expected in [0.3, 1.2] rad");
  EXPECT_EQ(message([](auto& s) { s.objective.slope_max = 0.05; }),
            "frontier objective: slope_max = 0.05, expected above slope_min and below 1.5 rad");
  EXPECT_EQ(message([](auto& s) { s.objective.gait.walk_steps = 10; }),
            "frontier objective: walk_steps = 10, expected at least 2 x max_period + 1");
  EXPECT_THROW(search::walker_of({0.1, 0.2}, small()), std::invalid_argument);
}

}  // namespace
