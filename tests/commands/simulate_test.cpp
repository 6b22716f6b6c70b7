// commands::simulate: the steps asked for are walked, by the model asked for, and the files are
// the summary returned.
#include "commands/simulate.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "commands_test_support.hpp"
#include "io/walker_file.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::SimulateRequest;
using pdw::commands::simulate;

SimulateRequest shipped(int steps) {
  SimulateRequest r;
  r.walker.file = pdw_test::walkers + "slope0.05-push.json";
  r.sim.max_steps = steps;
  return r;
}

TEST(SimulateCommand, StepsWithoutSecondsWalkThatManyStepsWithNoTimeLimit) {
  const auto s = simulate(shipped(20));
  EXPECT_EQ(s.walk.steps, 20);
  EXPECT_EQ(s.summary.at("steps"), 20);
  EXPECT_EQ(s.summary.at("model").at("model"), "ode");
  EXPECT_EQ(s.summary.at("walker"), pdw::io::walker_to_json(pdw::io::load_walker_file(pdw_test::walkers + "slope0.05-push.json").walker));
  EXPECT_TRUE(s.written.empty());
  EXPECT_TRUE(s.walk.samples.empty()) << "no trajectory is kept without a folder";
}

TEST(SimulateCommand, SecondsStopTheWalkFirstWhenGiven) {
  SimulateRequest r = shipped(300);
  r.seconds = 1.0;
  const auto s = simulate(r);
  EXPECT_LT(s.walk.steps, 300);
  EXPECT_LE(s.walk.sim_time, 1.0 + 1e-9);
}

TEST(SimulateCommand, TheExactModelWalksTheSameFile) {
  SimulateRequest r = shipped(10);
  r.model = "kneed";
  const auto s = simulate(r);
  EXPECT_EQ(s.walk.steps, 10);
  EXPECT_NE(s.summary.at("model").dump().find("kneed"), std::string::npos) << s.summary.at("model").dump();
}

TEST(SimulateCommand, AFolderGetsTheSummaryReturnedAndTheTrajectory) {
  const pdw_test::TestFolder dir("pdw-commands-simulate");
  SimulateRequest r = shipped(5);
  r.out = dir.path();
  const auto s = simulate(r);
  ASSERT_EQ(s.written,
            (std::vector<std::filesystem::path>{dir / "summary.json", dir / "trajectory.csv", dir / "events.csv"}));
  const auto summary = nlohmann::json::parse(pdw_test::file_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("steps"), s.summary.at("steps"));
  EXPECT_EQ(summary.at("walker"), s.summary.at("walker"));
  EXPECT_FALSE(s.walk.samples.empty());
}

TEST(SimulateCommand, AWalkThatNeverEndsIsRefused) {
  SimulateRequest r = shipped(0);
  r.seconds = 0.0;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { simulate(r); }, "give --steps or --seconds a positive value"));
}

}  // namespace
