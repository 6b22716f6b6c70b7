#include "io/ga_checkpoint.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "ga/algorithm.hpp"
#include "ga/thread_evaluator.hpp"
#include "ga/rng.hpp"
#include "ga/state_fingerprint.hpp"
#include "ga/test_problems.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

using ga::testing::fingerprint;

ga::GaState through_json(const ga::GaState& s) {
  return ga_state_from_json(nlohmann::json::parse(ga_state_to_json(s).dump(1)));
}

ga::GaSettings small_settings() {
  ga::GaSettings s;
  s.population = 16;
  s.generations = 20;
  s.stages = {{"first", 0, {"error", ga::Statistic::of_best, ga::Comparison::at_most, 1.0}, 0}, {"second", 1, {}, 0}};
  return s;
}

ga::GaState a_state(std::size_t generations) {
  ga::testing::ShiftedSphere p(3);
  auto s = small_settings();
  s.generations = generations;
  ga::ThreadEvaluator ev(p, 1);
  return ga::run(p, s, 77, ev);
}

TEST(GaCheckpoint, StateRoundTripsBitForBit) {
  const auto state = a_state(20);
  EXPECT_EQ(state.stage, 1u) << "the test wants a state that went through a stage change";
  EXPECT_EQ(fingerprint(through_json(state)), fingerprint(state));
}

TEST(GaCheckpoint, DoublesRoundTripBitForBitWhateverTheirBits) {
  auto state = a_state(2);
  ga::Rng rng(2024);
  std::vector<double> specials{0.0, -0.0, std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                               -std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                               0.1, 1.0 / 3.0, 2.9742e-17};
  std::vector<double> values = specials;
  while (values.size() < 30000) {
    const double v = std::bit_cast<double>(rng.next());
    if (!std::isnan(v)) values.push_back(v);  // random NaN payloads are not kept (one "nan" text)
  }
  // Spread the values over genes, fitness and metrics of the population.
  std::size_t k = 0;
  while (k < values.size()) {
    for (auto& ind : state.population) {
      for (double& g : ind.genes) g = values[k++ % values.size()];
      ind.evaluation.fitness = values[k++ % values.size()];
      for (double& m : ind.evaluation.metrics) m = values[k++ % values.size()];
    }
    const auto back = through_json(state);
    ASSERT_EQ(fingerprint(back), fingerprint(state)) << "batch ending at value " << k;
  }
}

TEST(GaCheckpoint, StopAtAnyGenerationAndResumeFromTheFileIsTheUninterruptedRun) {
  ga::testing::ShiftedSphere p(3);
  const auto s = small_settings();
  std::string whole;
  {
    ga::ThreadEvaluator ev(p, 2);
    whole = fingerprint(ga::run(p, s, 31, ev));
  }
  const pdw_test::TestFolder dir;
  const auto path = dir / "checkpoint.json";
  for (std::size_t k : {0u, 1u, 7u, 19u}) {
    {
      ga::ThreadEvaluator ev(p, 1);
      auto state = ga::start_uniform(p, s, 31, ev);
      for (std::size_t g = 0; g < k; ++g) ga::next_generation(p, s, state, ev);
      write_ga_checkpoint(path, state);
    }  // the "killed" run ends here
    ga::ThreadEvaluator ev(p, 4);
    auto resumed = read_ga_checkpoint(path);
    while (!ga::finished(s, resumed)) ga::next_generation(p, s, resumed, ev);
    EXPECT_EQ(fingerprint(resumed), whole) << "stopped after generation " << k;
  }
}

TEST(GaCheckpoint, KeepsTheCallersExtraBesideTheState) {
  const auto state = a_state(3);
  const pdw_test::TestFolder dir;
  const auto path = dir / "checkpoint.json";
  const nlohmann::json extra{{"config", "paper.toml"}, {"population", 16}};
  write_ga_checkpoint(path, state, extra);
  const auto back = read_ga_checkpoint_with_extra(path);
  EXPECT_EQ(back.extra, extra);
  EXPECT_EQ(fingerprint(back.state), fingerprint(state));
  write_ga_checkpoint(path, state);
  EXPECT_TRUE(read_ga_checkpoint_with_extra(path).extra.is_null());
}

TEST(GaCheckpoint, DamagedCheckpointsNameTheKey) {
  auto j = ga_state_to_json(a_state(3));
  auto message = [](const nlohmann::json& x) {
    try {
      ga_state_from_json(x);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto k = j;
  k.erase("rng");
  EXPECT_NE(message(k).find("no key 'rng'"), std::string::npos) << message(k);
  k = j;
  k["population"][2]["genes"][1] = "abc";
  EXPECT_NE(message(k).find("$.population[2].genes[1]"), std::string::npos) << message(k);
  k = j;
  k["population"][1]["genes"].push_back(1.0);
  EXPECT_NE(message(k).find("population[1] has 4 genes, expected 3"), std::string::npos) << message(k);
  // A short first individual is blamed, not the second (the first's length was taken as right).
  k = j;
  k["population"][0]["genes"].erase(0);
  EXPECT_NE(message(k).find("population[0] has 2 genes, expected 3 (as "), std::string::npos) << message(k);
  k = j;
  k["format"] = "something";
  EXPECT_NE(message(k).find("$.format"), std::string::npos) << message(k);
  k = j;
  k["rng"][0] = "0x12";
  EXPECT_NE(message(k).find("$.rng[0]"), std::string::npos) << message(k);
  EXPECT_THROW(read_ga_checkpoint("/nonexistent/pdw.json"), std::runtime_error);
}

}  // namespace
}  // namespace pdw::io
