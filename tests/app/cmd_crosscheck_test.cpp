// pdw crosscheck as users meet it: bad input exits 2 with a message naming the input, the value and
// what was expected, before any simulation; a run writes crosscheck.json and crosscheck.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "shared/walker_folder.hpp"

namespace {

using pdw_test::CommandRun;
using pdw_test::pdw;

TEST(CmdCrosscheck, AMechanismFileIsRefusedNamingTheFile) {
  const CommandRun r = pdw("crosscheck " + pdw_test::shipped_walkers_dir + "slope0.05-push.json " + pdw_test::shipped_walkers_dir + "compass-gait.json");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("compass-gait.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("general mechanism"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("order in dt"), std::string::npos) << "nothing is computed before every file is read: " << r.output;
}

TEST(CmdCrosscheck, BadTimeStepsAndFrictionAreRefused) {
  CommandRun r = pdw("crosscheck " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --dts 0.001,0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--dts: crosscheck: time step 0: expected a number in [1e-06, 0.1] (time units), the range of sim.dt"), std::string::npos) << r.output;
  // Said once, after pdw's own prefix (it was "pdw: pdw crosscheck: --dts: ...").
  EXPECT_NE(r.output.find("pdw: --dts: crosscheck: time step 0"), std::string::npos) << r.output;
  r = pdw("crosscheck " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --dts 0.5");  // was accepted: "a joint pulled apart"
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("pdw: --dts: crosscheck: time step 0.5: expected a number in [1e-06, 0.1] (time units), the range of sim.dt"), std::string::npos) << r.output;
  r = pdw("crosscheck " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --dts 0.001,0.001");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("time step 0.001 is given twice"), std::string::npos) << r.output;
  r = pdw("crosscheck " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --coulomb-friction -1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--coulomb-friction = -1: expected a number in [0, 1e+09]"), std::string::npos) << r.output;
}

TEST(CmdCrosscheck, WritesItsFilesWithTheSettingsEchoed) {
  const auto dir = pdw_test::scratch("pdw_crosscheck_out");
  std::filesystem::remove_all(dir);
  const CommandRun r = pdw("crosscheck " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --dts 0.002,0.001 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("order in dt"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "crosscheck.json"));
  EXPECT_EQ(j["settings"]["dts"], nlohmann::json({0.002, 0.001}));
  EXPECT_TRUE(j["settings"]["sim"].contains("coulomb_friction"));
  ASSERT_EQ(j["walkers"].size(), 1u);
  EXPECT_EQ(j["walkers"][0]["ode"].size(), 2u);
  EXPECT_EQ(j["walkers"][0]["orders"]["cycle_period"].size(), 1u);
  EXPECT_TRUE(j["walkers"][0]["exact"]["cycle"]["found"].get<bool>());
  std::ifstream csv(dir / "crosscheck.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header.rfind("walker,dt,", 0), 0u) << header;
  EXPECT_NE(row.find("slope0.05-push.json,0.002,"), std::string::npos) << row;
}

}  // namespace
