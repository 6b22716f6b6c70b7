// commands::simulate: the steps asked for are walked, by the model asked for, and the files are
// the summary returned.
#include "commands/simulate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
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
  EXPECT_TRUE(s.walk.rows.empty()) << "no trajectory is kept without a folder";
}

TEST(SimulateCommand, SecondsStopTheWalkFirstWhenGiven) {
  SimulateRequest r = shipped(300);
  r.seconds = 1.0;
  const auto s = simulate(r);
  EXPECT_LT(s.walk.steps, 300);
  EXPECT_LE(s.walk.time, 1.0 + 1e-9);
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
  EXPECT_FALSE(s.walk.rows.empty());
}

// The default interval follows the time step (issue 26, probe 7 refuses an interval that is no
// whole number of steps): at dt 0.0003 the rows are 33 steps, 0.0099, apart, and the summary says so.
TEST(SimulateCommand, TheDefaultIntervalIsAWholeNumberOfTimeSteps) {
  SimulateRequest r = shipped(1);
  r.sim.dt = 0.0003;
  r.keep_trajectory = true;
  EXPECT_DOUBLE_EQ(pdw::commands::sample_interval(r), 33 * 0.0003);
  const auto s = simulate(r);
  ASSERT_GE(s.walk.rows.size(), 3u);
  EXPECT_NEAR(s.walk.rows[2][0] - s.walk.rows[1][0], 33 * 0.0003, 1e-12);
  EXPECT_DOUBLE_EQ(s.summary.at("settings").at("sample_interval").get<double>(), 33 * 0.0003);
  r.sample_interval = 0.001;  // 3.33 steps
  EXPECT_THROW(simulate(r), std::invalid_argument) << "an interval set by the caller is taken as it is, or refused";
}

TEST(SimulateCommand, AWalkThatNeverEndsIsRefused) {
  SimulateRequest r = shipped(0);
  r.seconds = 0.0;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { simulate(r); }, "give steps or seconds a positive value"));
}

}  // namespace

TEST(SimulateCommand, AMechanismFileIsWalkedByItsOwnModelWithoutAFlag) {
  SimulateRequest r;
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  r.sim.max_steps = 5;
  const auto s = simulate(r);
  EXPECT_EQ(s.model, "mechanism");
  EXPECT_EQ(s.walk.steps, 5);
  EXPECT_EQ(s.summary.at("model").at("model"), "kneed");
  r.model = "ode";
  EXPECT_THROW(
      try { simulate(r); } catch (const pdw::io::WalkerFileError& e) {
        EXPECT_NE(std::string(e.what()).find("is a mechanism walker, which has one model: model ode"), std::string::npos) << e.what();
        throw;
      },
      pdw::io::WalkerFileError);
}

TEST(SimulateCommand, TheRimlessWheelRollsItsStepsAndWritesItsOwnColumns) {
  const pdw_test::TestFolder dir("pdw-commands-simulate-rimless");
  SimulateRequest r;
  r.walker.file = pdw_test::walkers + "rimless-wheel.json";
  r.sim.max_steps = 6;
  r.out = dir.path();
  const auto s = simulate(r);
  EXPECT_EQ(s.model, "rimless_wheel");
  EXPECT_EQ(s.walk.steps, 6);
  EXPECT_EQ(s.summary.at("outcome"), "walking");
  EXPECT_NEAR(s.summary.at("distance").get<double>(), 6 * 2 * std::sin(std::numbers::pi / 8), 1e-12);
  const std::string csv = pdw_test::file_text(dir / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,hub_y,hub_z,theta,omega,spoke,energy");
  const std::string events = pdw_test::file_text(dir / "events.csv");
  EXPECT_EQ(std::count(events.begin(), events.end(), '\n'), 7) << events;  // the header and 6 spoke strikes
}
