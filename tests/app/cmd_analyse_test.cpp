// The `pdw analyse` command end to end: files written, exit codes of --assert-periodic.  The
// analysis the command returns (roughness, the model chosen): tests/commands/analyse_test.cpp.
#include <gtest/gtest.h>
#include "app_test_support.hpp"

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
