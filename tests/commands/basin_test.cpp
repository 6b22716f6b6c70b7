// commands::basin: the grid parsed into the settings, the model chosen, the files written, and a
// grid that does not parse refused naming its flag.
#include "commands/basin.hpp"

#include <gtest/gtest.h>

#include "commands_test_support.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::BasinRequest;
using pdw::commands::basin;

BasinRequest small_grid() {
  BasinRequest r;
  r.walker.file = pdw_test::walkers + "slope0.05-push.json";
  r.theta = "0.15:0.2:0.05";
  r.push = "0.1:0.2:0.1";
  return r;
}

TEST(BasinCommand, EveryCellOfTheGridIsMeasuredAndWritten) {
  const pdw_test::TestFolder dir("pdw-commands-basin");
  BasinRequest r = small_grid();
  r.out = dir.path();
  const auto b = basin(r);
  EXPECT_EQ(b.settings.model, pdw::evolve::BasinModel::exact);
  EXPECT_EQ(b.settings.thetas, (std::vector<double>{0.15, 0.2}));
  EXPECT_EQ(b.settings.pushes, (std::vector<double>{0.1, 0.2}));
  ASSERT_EQ(b.basin.cells.size(), 4u);
  EXPECT_DOUBLE_EQ(b.basin.cells[1].theta, 0.15);  // theta-major
  EXPECT_DOUBLE_EQ(b.basin.cells[1].push, 0.2);
  EXPECT_GE(b.basin.period, 1);
  EXPECT_FALSE(b.summary.empty());
  ASSERT_EQ(b.written, (std::vector<std::filesystem::path>{dir / "basin.csv", dir / "basin.json"}));
  for (const auto& f : b.written) EXPECT_TRUE(std::filesystem::exists(f)) << f;
}

TEST(BasinCommand, OdeIsTheOdeWalker) {
  BasinRequest r = small_grid();
  r.model = "ode";
  r.theta = "0.15";
  r.push = "0.1";
  r.settings.sim.dt = 0.002;
  const auto b = basin(r);
  EXPECT_EQ(b.settings.model, pdw::evolve::BasinModel::ode);
  EXPECT_EQ(b.basin.cells.size(), 1u);
  EXPECT_TRUE(b.written.empty());
}

TEST(BasinCommand, NoOrbitInTheWalkersOwnWalkIsUnsuccessful) {
  BasinRequest r = small_grid();
  r.settings.steps = 20;  // too short a walk for the orbit to show
  EXPECT_TRUE(pdw_test::FailsWith([&] { basin(r); }, pdw::commands::Failure::Kind::unsuccessful,
                                  "slope0.05-push.json: no orbit found from the walker's own walk (not periodic)"));
}

// A grid of more starts than measure_basin may hold is refused before the walker file is read.
TEST(BasinCommand, AGridOfTooManyStartsIsRefusedBeforeAnyWork) {
  BasinRequest r = small_grid();
  r.walker.file = "/nonexistent/walker.json";
  r.theta = "0.2:0.3:n10000";
  r.push = "0.1:0.2:n101";
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { basin(r); }, "pdw basin: theta x push: 10000 x 101 values give 1.01e+06 starts, "
                                                        "more than the limit of 1000000"));
  r.push = "0.1:0.2:n100";  // 1e6 starts: the grid passes, and the walker file is read next
  try {
    basin(r);
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("walker file '/nonexistent/walker.json'"), std::string::npos) << e.what();
  }
}

TEST(BasinCommand, AGridThatDoesNotParseIsRefusedNamingItsFlag) {
  BasinRequest r = small_grid();
  r.theta = "1:0:1";
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { basin(r); }, "pdw basin: theta '1:0:1'"));
  r = small_grid();
  r.push = "0.1:0.2";
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { basin(r); }, "pdw basin: push '0.1:0.2'"));
}

}  // namespace

TEST(BasinCommand, AWalkerWithoutGenesIsRefusedSayingWhy) {
  for (const char* file : {"rimless-wheel.json", "compass-gait.json"}) {
    BasinRequest r = small_grid();
    r.walker.file = pdw_test::walkers + file;
    EXPECT_TRUE(pdw_test::IsBadRequest([&] { basin(r); }, "walker: the basin's grid varies a gene walker's start")) << file;
  }
}
