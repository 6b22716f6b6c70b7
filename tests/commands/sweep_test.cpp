// commands::sweep: the model chosen, the start and slopes checked, the diagram returned and
// written, and each request it refuses with the input named.
#include "commands/sweep.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "commands_test_support.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::SweepRequest;
using pdw::commands::sweep;
using pdw_test::IsBadRequest;
using pdw_test::IsBadRequestAbout;

SweepRequest simplest(const std::string& slopes) {
  SweepRequest r;
  r.model = "simplest";
  r.slopes = slopes;
  return r;
}

TEST(SweepCommand, TheSimplestModelFlipsNear0_0151AndTheFilesAreTheDiagramReturned) {
  const pdw_test::TestFolder dir("pdw-commands-sweep");
  SweepRequest r = simplest("0.0148:0.0154:0.0002");
  r.overrides.transient = 100;
  r.overrides.kept = 16;
  r.out = dir.path();
  std::vector<std::string> notes;
  const auto s = sweep(r, [&](const std::string& line) { notes.push_back(line); });
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "4 slopes 0.0148 .. 0.0154, period-1 orbit from slope 0.0148");  // the own 0.009, clamped
  const auto& j = s.sweep;
  ASSERT_GE(j.at("bifurcations").size(), 1u);
  EXPECT_EQ(j.at("bifurcations").at(0).at("kind"), "flip");
  EXPECT_GT(j.at("bifurcations").at(0).at("slope").get<double>(), 0.0150);
  EXPECT_LT(j.at("bifurcations").at(0).at("slope").get<double>(), 0.0152);
  EXPECT_EQ(j.at("slopes").at("count"), 4);
  EXPECT_EQ(j.at("settings").at("brute").at("transient_steps"), 100);
  EXPECT_EQ(s.settings.brute.transient_steps, 100);
  // The continuation steps no further than the grid.
  EXPECT_DOUBLE_EQ(s.settings.continuation.max_slope_step, 0.0002);
  EXPECT_NE(s.report.find("flip"), std::string::npos) << s.report;
  ASSERT_EQ(s.written, (std::vector<std::filesystem::path>{dir / "sweep.json", dir / "sweep.csv"}));
  EXPECT_EQ(nlohmann::json::parse(pdw_test::file_text(dir / "sweep.json")), s.sweep);
}

TEST(SweepCommand, TheExactModelLocatesTheCompassGaitsFirstFlipWithItsExactJacobian) {
  SweepRequest r;
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  r.model = "kneed";
  r.slopes = "0.0525:0.0775:0.0005";
  r.settings.max_period = 2;
  r.overrides.transient = 40;
  r.overrides.kept = 12;
  const auto s = sweep(r);
  EXPECT_TRUE(s.written.empty());
  const auto& j = s.sweep;
  EXPECT_EQ(j.at("source").at("model"), "kneed");
  EXPECT_EQ(j.at("source").at("jacobian"), "exact");
  ASSERT_GE(j.at("bifurcations").size(), 1u);
  const auto& flip = j.at("bifurcations").at(0);
  EXPECT_EQ(flip.at("kind"), "flip");
  EXPECT_EQ(flip.at("period_after"), 2);
  // 0.0766356316 over 0.04..0.1 on a grid 5e-4 (docs/sweep.md); located to 1e-9 whatever the grid.
  EXPECT_NEAR(flip.at("slope").get<double>(), 0.0766356316, 1e-8);
  EXPECT_LE(flip.at("slope_bracket").get<double>(), 1e-9);
  for (const auto& p : j.at("branches").at(0).at("points")) {
    EXPECT_LE(p.at("residual").get<double>(), 1e-10);
    EXPECT_EQ(p.at("stable").get<bool>(), p.at("slope").get<double>() < flip.at("slope").get<double>()) << p.at("slope");
  }
  ASSERT_EQ(j.at("branches").size(), 2u);
  EXPECT_EQ(j.at("branches").at(1).at("period"), 2);
}

TEST(SweepCommand, AGeneWalkerStartsAtItsOwnSlopeInTheExactModel) {
  SweepRequest r;
  r.walker.file = pdw_test::walkers + "slope0.05-push.json";
  r.model = "kneed";
  r.slopes = "0.05:0.052:0.002";
  r.overrides.transient = 30;
  r.overrides.kept = 12;
  const auto s = sweep(r);
  EXPECT_EQ(s.sweep.at("source").at("start_slope"), 0.05);
  EXPECT_NE(s.report.find("reached the end of the slope range at 0.052"), std::string::npos) << s.report;
  EXPECT_NE(s.report.find("period 1: 0.05 .. 0.052"), std::string::npos) << s.report;  // the free walk
}

TEST(SweepCommand, RefusesSlopesStartsAndModelsNamingTheInput) {
  EXPECT_TRUE(IsBadRequest([] { sweep(simplest("0.01:0.02")); }, "slopes '0.01:0.02': a range needs three fields A:B:STEP"));
  EXPECT_TRUE(IsBadRequest([] { sweep(simplest("0.02:0.01:0.001")); }, "the end B = 0.01 is below the start A = 0.02"));
  EXPECT_TRUE(IsBadRequest([] { sweep(simplest("0:0.01:0.001")); },
                           "slope 0 out of range for the simplest model, expected 0 < slope < 0.1"));
  SweepRequest few = simplest("0.01:0.02:0.001");
  few.overrides.kept = 4;
  EXPECT_TRUE(IsBadRequestAbout([&] { sweep(few); }, "kept", "kept 4: too few to tell a period, expected >= 9"));
  SweepRequest start = simplest("0.01:0.02:0.001");
  start.start_slope = 0.03;
  EXPECT_TRUE(IsBadRequestAbout([&] { sweep(start); }, "start_slope", "start_slope 0.03 lies outside slopes [0.01, 0.02]"));
  SweepRequest kneed;
  kneed.model = "kneed";
  kneed.slopes = "0.05";
  EXPECT_TRUE(IsBadRequest([&] { sweep(kneed); }, "model kneed sweeps a walker: give its WALKER.json"));
  kneed.walker.file = pdw_test::walkers + "compass-gait.json";
  kneed.overrides.fd_step = 1e-4;
  EXPECT_TRUE(IsBadRequestAbout([&] { sweep(kneed); }, "fd_step", "fd_step: the exact model's Jacobian is exact"));
  SweepRequest both = simplest("0.05");
  both.walker.file = pdw_test::walkers + "compass-gait.json";
  EXPECT_TRUE(IsBadRequest([&] { sweep(both); }, "give a WALKER.json or model simplest, not both"));
  SweepRequest steep;
  steep.walker.file = pdw_test::walkers + "slope0.05-push.json";
  steep.slopes = "2";
  EXPECT_TRUE(IsBadRequest([&] { sweep(steep); }, "slope 2 out of range, expected |slope| < 1.5 rad"));
}

TEST(SweepCommand, NoOrbitAtTheStartIsUnsuccessfulNotABadRequest) {
  // The paper's Table 1 walker falls from its own start at 0.2974 (docs/model.md).
  SweepRequest r;
  r.walker.file = pdw_test::walkers + "counterexamples/paper-table1.json";
  r.model = "kneed";
  r.slopes = "0.2974";
  EXPECT_TRUE(pdw_test::FailsWith([&] { sweep(r); }, pdw::commands::Failure::Kind::unsuccessful,
                                  "pdw sweep: the walker falls at slope 0.2974 after 0 of 100 steps"));
}

}  // namespace
