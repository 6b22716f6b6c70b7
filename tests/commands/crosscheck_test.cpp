// commands::crosscheck: every file read before any work, the table and files of what was
// computed, and bad time steps refused naming --dts.
#include "commands/crosscheck.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "commands_test_support.hpp"
#include "io/walker_file.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::CrosscheckRequest;
using pdw::commands::crosscheck;

TEST(CrosscheckCommand, OneWalkerAtTwoTimeStepsIsTabledAndWritten) {
  const pdw_test::TestFolder dir("pdw-commands-crosscheck");
  CrosscheckRequest r;
  r.walkers = {pdw_test::walkers + "slope0.05-push.json"};
  r.settings.dts = {0.002, 0.001};
  r.settings.exact_steps = 20;
  r.out = dir.path();
  std::vector<std::string> notes;
  const auto c = crosscheck(r, [&](const std::string& line) { notes.push_back(line); });
  EXPECT_EQ(notes, r.walkers);
  ASSERT_EQ(c.walkers.size(), 1u);
  EXPECT_EQ(c.walkers[0].walker, r.walkers[0]);
  EXPECT_EQ(c.walkers[0].result.ode.size(), 2u);
  EXPECT_NE(c.table.find("order in dt"), std::string::npos) << c.table;
  ASSERT_EQ(c.written, (std::vector<std::filesystem::path>{dir / "crosscheck.json", dir / "crosscheck.csv"}));
  const auto j = nlohmann::json::parse(pdw_test::file_text(dir / "crosscheck.json"));
  EXPECT_EQ(j.at("settings").at("dts"), nlohmann::json({0.002, 0.001}));
}

// A file of one model (the compass gait, a rimless wheel) is a bad request saying what crosscheck
// compares, before any work.
TEST(CrosscheckCommand, AFileOfOneModelFailsBeforeAnyWork) {
  CrosscheckRequest r;
  r.walkers = {pdw_test::walkers + "slope0.05-push.json", pdw_test::walkers + "compass-gait.json"};
  std::vector<std::string> notes;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { crosscheck(r, [&](const std::string& line) { notes.push_back(line); }); },
                                     "compass-gait.json: walker file '" + pdw_test::walkers +
                                         "compass-gait.json': describes a general mechanism ('mechanism', not 'genes'): only the "
                                         "exact model simulates it, not a gene walker: crosscheck compares a gene walker's two "
                                         "models (the ODE walker and the exact model), and a mechanism walker has one"));
  EXPECT_TRUE(notes.empty()) << notes.front();
  r.walkers = {pdw_test::walkers + "rimless-wheel.json"};
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { crosscheck(r); }, "is a rimless_wheel walker ('model' is \"rimless_wheel\"), not a gene walker"));
}

TEST(CrosscheckCommand, BadTimeStepsAreRefusedNamingDts) {
  CrosscheckRequest r;
  r.walkers = {pdw_test::walkers + "slope0.05-push.json"};
  r.settings.dts = {0.001, 0.0};
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { crosscheck(r); }, "dts: crosscheck: time step 0: expected a number in [1e-06, 0.1] (time units), the range of sim.dt"));
  r.settings.dts = {0.001, 0.001};
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { crosscheck(r); }, "time step 0.001 is given twice"));
}

}  // namespace
