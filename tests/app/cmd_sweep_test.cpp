// The `pdw sweep` command end to end: files and figures written, and every bad input a clear
// error naming the flag, the value and what was expected, with a non-zero exit.  The diagrams
// themselves (the exact model's flip, a gene walker's branch): tests/commands/sweep_test.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app_test_support.hpp"
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using pdw_test::scratch;

struct SweepRun {
  int status;
  std::string err;
};

SweepRun sweep(const std::string& arguments) {
  const fs::path err = scratch("pdw_cmd_sweep_test.err");
  const std::string command =
      std::string(PDW_BINARY) + " sweep " + arguments + " >/dev/null 2>" + err.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

void expect_error(const std::string& arguments, int status, const std::string& message) {
  const SweepRun r = sweep(arguments);
  EXPECT_EQ(r.status, status) << arguments << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << arguments << "\n" << r.err;
}

TEST(CmdSweep, SimplestModelWritesTheSweepAndItsFigures) {
  const fs::path dir = scratch("pdw_cmd_sweep_test");
  fs::remove_all(dir);
  const SweepRun r = sweep("--model simplest --slopes 0.0148:0.0154:0.0002 --transient 100 --steps 16 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("flip"), std::string::npos) << r.err;
  std::ifstream in(dir / "sweep.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("slopes").at("count"), 4);
  EXPECT_EQ(j.at("settings").at("brute").at("transient_steps"), 100);  // the flags reached the sweep
  EXPECT_TRUE(fs::exists(dir / "sweep.csv"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    for (const char* f : {"bifurcation.png", "bifurcation.svg", "bifurcation.gp", "bifurcation.dat", "multipliers.png",
                          "multipliers.svg", "multipliers.gp", "multipliers.dat"})
      EXPECT_TRUE(fs::exists(dir / "figures" / f)) << f;
  }
  fs::remove_all(dir);
}

TEST(CmdSweep, MalformedReversedZeroNegativeOrTooManySlopesExitTwo) {
  expect_error("--model simplest --slopes 0.01:0.02", 2, "--slopes '0.01:0.02': a range needs three fields A:B:STEP");
  expect_error("--model simplest --slopes 0.01:abc:0.001", 2, "--slopes '0.01:abc:0.001': the end B 'abc' is not a finite number");
  expect_error("--model simplest --slopes 0.02:0.01:0.001", 2, "the end B = 0.01 is below the start A = 0.02, expected A <= B");
  expect_error("--model simplest --slopes 0.01:0.02:0", 2, "the step STEP = 0 must be > 0");
  expect_error("--model simplest --slopes 0.01:0.02:-0.001", 2, "the step STEP = -0.001 must be > 0");
  expect_error("--model simplest --slopes 0.01:0.02:1e-9", 2, "more than the limit of 100000");
  expect_error("--model simplest --slopes 0.01:0.02:0.001 --steps 4", 2,
               "--steps 4: too few to tell a period, expected >= 9");
  expect_error("--model simplest --slopes 0:0.01:0.001", 2, "slope 0 out of range for the simplest model, expected 0 < slope < 0.1");
  expect_error("--model simplest --slopes 0.01:0.02:0.001 --start-slope 0.03", 2, "--start-slope 0.03 lies outside --slopes");
  const SweepRun missing = sweep("--model simplest");  // CLI11's own usage error, exit 106
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.err.find("--slopes is required"), std::string::npos) << missing.err;
}

TEST(CmdSweep, AWalkerWithNoOrbitAtTheFirstSlopeExitsOne) {
  // The paper's Table 1 walker falls after 2 steps in this model (docs/model.md).
  expect_error(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/counterexamples/paper-table1.json --slopes 0.2974 --no-plot", 1,
               "the walker falls at slope 0.2974 after");
}

TEST(CmdSweep, BadInputForTheExactModelIsAClearError) {
  const std::string root = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/";
  expect_error(root + "compass-gait.json --model kneed --slopes 0.06:0.05:0.001", 2,
               "the end B = 0.05 is below the start A = 0.06, expected A <= B");
  expect_error(root + "compass-gait.json --model kneed --slopes 0.05:0.06:0", 2, "the step STEP = 0 must be > 0");
  expect_error(root + "compass-gait.json --model kneed --slopes 0.05:0.06:0.001 --fd-step 1e-4", 2,
               "--fd-step: the exact model's Jacobian is exact");
  expect_error("--model kneed --slopes 0.05", 2, "--model kneed sweeps a walker: give its WALKER.json");
  // A mechanism file is swept by its own model with no flag; it has no ODE walker to ask for.
  expect_error(root + "compass-gait.json --model ode --slopes 0.05", 2, "is a mechanism walker, which has one model: --model ode");
  // No orbit at the start: Table 1's walker falls from its own start at 0.2974.
  expect_error(root + "counterexamples/paper-table1.json --model kneed --slopes 0.2974 --no-plot", 1,
               "the walker falls at slope 0.2974 after 0 of 100 steps");
}

}  // namespace
