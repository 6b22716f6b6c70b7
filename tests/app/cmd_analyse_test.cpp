// The `pdw analyse` command end to end: files written, exit codes of --assert-periodic.
#include <gtest/gtest.h>
#include "app_test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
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

TEST(CmdAnalyse, RoughnessGoesIntoGaitJsonAndATableOnStderr) {
  const auto dir = pdw_test::scratch("pdw_cmd_analyse_roughness_test");
  std::filesystem::remove_all(dir);
  const std::string command = std::string(PDW_BINARY) + " analyse --model simplest --slope 0.009 --roughness --out " +
                              dir.string() + " 2>" + (dir.string() + ".stderr") + " >/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream gait(dir / "gait.json");
  const auto r = nlohmann::json::parse(gait).at("roughness");
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r.at("steps").size(), 11u);                // 1e-7 .. 1e-2, two per decade
  EXPECT_EQ(r.at("quotient").at(0).size(), 4u);        // the simplest walker's 4 coordinates
  for (const auto& plateau : r.at("plateaus")) EXPECT_TRUE(plateau.is_object());  // a smooth map
  std::ifstream err(dir.string() + ".stderr");
  const std::string table((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(table.find("roughness of the stride map"), std::string::npos) << table;
  EXPECT_NE(table.find("plateau"), std::string::npos) << table;
  std::filesystem::remove_all(dir);
  std::filesystem::remove(dir.string() + ".stderr");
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
