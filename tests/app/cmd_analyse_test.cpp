// The `pdw analyse` command end to end: files written, exit codes of --assert-periodic.  The
// analysis the command returns (roughness, the model chosen): tests/commands/analyse_test.cpp.
#include <gtest/gtest.h>
#include "app_test_support.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

namespace {

int run(const std::string& arguments) {
  const std::string command = std::string(PDW_BINARY) + " analyse " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CmdAnalyse, SimplestModelWritesAPeriodicStableGait) {
  const auto dir = pdw_test::scratch("pdw_cmd_analyse_test");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(run("--model simplest --slope 0.009 --out " + dir.string() + " --assert-periodic"), 0);
  std::ifstream gait(dir / "gait.json");
  const auto j = nlohmann::json::parse(gait);
  EXPECT_EQ(j.at("period"), 1);
  EXPECT_EQ(j.at("stable"), true);
  EXPECT_DOUBLE_EQ(j.at("source").at("slope").get<double>(), 0.009);
  EXPECT_TRUE(std::filesystem::exists(dir / "return_map.csv"));
  std::filesystem::remove_all(dir);
}

TEST(CmdAnalyse, AssertPeriodicFailsWithOneWhenTheWalkerFallsOrWanders) {
  EXPECT_EQ(run("--model simplest --gait short --assert-periodic"), 1);   // the unstable gait: falls
  EXPECT_EQ(run("--model simplest --slope 0.0185 --assert-periodic"), 1);  // chaotic
}

TEST(CmdAnalyse, BadInputExitsTwo) {
  EXPECT_EQ(run("--model simplest --slope -1"), 2);
  EXPECT_EQ(run("--model simplest --steps 0"), 2);
  EXPECT_EQ(run(""), 2);
}

}  // namespace

namespace {

// Users' data: the example sections are periodic and stable (0); sections that wander are not (1);
// bad data and bad requests exit 2.
TEST(CmdAnalyse, DataExitCodes) {
  const auto dir = pdw_test::scratch("pdw_cmd_analyse_data_test");
  std::filesystem::create_directories(dir);
  const std::string example = std::string(PDW_SOURCE_ROOT) + "/examples/consumer/data/simplest_walker_sections.csv";
  EXPECT_EQ(run("--data " + example + " --out " + (dir / "out").string() + " --assert-periodic"), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "gait.json"));
  {
    std::ofstream walk(dir / "walk.csv");  // a random walk: no period
    walk << "x,y\n";
    double x = 0, y = 0;
    for (int n = 0; n < 200; ++n) {
      x += std::sin(n * 12.9898) * 0.1;
      y += std::cos(n * 78.233) * 0.1;
      walk << x << "," << y << "\n";
    }
  }
  EXPECT_EQ(run("--data " + (dir / "walk.csv").string() + " --assert-periodic"), 1);
  std::ofstream(dir / "ragged.csv") << "x,y\n1,2\n3\n";
  EXPECT_EQ(run("--data " + (dir / "ragged.csv").string()), 2);
  EXPECT_EQ(run("--data " + example + " --event \"x crosses 0\""), 2);
  EXPECT_EQ(run(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/compass-gait.json --data " + example), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
