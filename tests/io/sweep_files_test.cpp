// sweep.json and sweep.csv of a sweep whose answer is known in closed form (a flip at slope 0 of
// x' = -(1 + g) x + x^3): keys, values, row counts, and numbers that read back exactly.
#include "io/sweep_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

namespace pdw::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

analysis::SweepResult flip_sweep(analysis::SweepSettings& s) {
  analysis::StrideMapFamily f;
  f.at = [](double g) -> analysis::StrideMap {
    return [g](const Eigen::VectorXd& x) {
      analysis::StrideOutcome o;
      o.ok = true;
      o.next = Eigen::VectorXd::Constant(1, -(1.0 + g) * x(0) + x(0) * x(0) * x(0));
      o.period = 2.0 + x(0);
      return o;
    };
  };
  std::vector<double> slopes;
  for (int i = 0; i <= 8; ++i) slopes.push_back(-0.1 + 0.025 * i);
  s.continuation.max_slope_step = 0.025;
  s.continuation.corrector.analysis.newton_tolerance = 1e-12;
  s.continuation.corrector.slope_difference_step = 1e-6;
  s.brute.transient_steps = 20;
  s.brute.kept_steps = 4;
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(1, 0.01);
  return analysis::sweep_slopes(f, slopes, {.slope = -0.1, .orbit_guess = start, .walk_start = start, .walk_failure = {}}, s);
}

TEST(SweepReport, JsonHasTheBranchesTheBifurcationsAndTheSettings) {
  analysis::SweepSettings s;
  const auto r = flip_sweep(s);
  const SweepContext context{{{"model", "test"}}, {{"spec", "-0.1:0.1:0.025"}}, {"x"}, {"a caveat"}};
  const nlohmann::json j = sweep_json(r, s, context);
  EXPECT_EQ(j.at("source").at("model"), "test");
  EXPECT_EQ(j.at("slopes").at("spec"), "-0.1:0.1:0.025");
  EXPECT_EQ(j.at("section_coordinates"), nlohmann::json({"x"}));
  EXPECT_EQ(j.at("warnings"), nlohmann::json({"a caveat"}));
  EXPECT_EQ(j.at("settings").at("continuation").at("max_slope_step"), 0.025);
  EXPECT_EQ(j.at("settings").at("brute").at("kept_steps"), 4);
  EXPECT_EQ(j.at("settings").at("max_period"), 8);
  const auto& flip = j.at("bifurcations").at(0);
  EXPECT_EQ(flip.at("kind"), "flip");
  EXPECT_NEAR(flip.at("slope").get<double>(), 0.0, 1e-9);
  EXPECT_EQ(flip.at("period_before"), 1);
  EXPECT_EQ(flip.at("period_after"), 2);
  EXPECT_NEAR(flip.at("multiplier").at(0).get<double>(), -1.0, 1e-6);
  ASSERT_EQ(j.at("branches").size(), 2u);
  const auto& point = j.at("branches").at(1).at("points").at(3);
  EXPECT_EQ(j.at("branches").at(1).at("period"), 2);
  EXPECT_EQ(j.at("branches").at(1).at("parent"), 0);
  EXPECT_EQ(point.at("orbit").size(), 2u);
  EXPECT_EQ(point.at("step_periods").size(), 2u);
  EXPECT_EQ(point.at("stable"), true);
  EXPECT_EQ(point.at("slope").get<double>(), r.branches[1].points[3].slope);
  EXPECT_EQ(j.at("brute_force").at("samples").size(), 9u);
  EXPECT_TRUE(j.at("brute_force").at("fell_at").is_null());
}

TEST(SweepReport, CsvHasOneRowPerOrbitPointAndPerKeptSection) {
  analysis::SweepSettings s;
  const auto r = flip_sweep(s);
  const std::string csv = sweep_csv(r, {"x"});
  EXPECT_THAT(csv, StartsWith("kind,branch,period,slope,step,stable,max_modulus,step_period,x\n"));
  std::size_t expected = 1 + 9 * 4;  // header, brute force
  for (const auto& b : r.branches) expected += b.points.size() * static_cast<std::size_t>(b.period);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), expected);
  // The first branch row reads back to the first point's numbers exactly.
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  const auto& p = r.branches[0].points[0];
  std::ostringstream want;
  want.precision(17);
  EXPECT_THAT(row, StartsWith("branch,0,1,"));
  const auto field = [&](int n) {
    std::istringstream f(row);
    std::string v;
    for (int i = 0; i <= n; ++i) std::getline(f, v, ',');
    return v;
  };
  EXPECT_EQ(std::stod(field(3)), p.slope);
  EXPECT_EQ(field(4), "0");
  EXPECT_EQ(field(5), "1");
  EXPECT_EQ(std::stod(field(7)), p.step_periods[0]);
  EXPECT_EQ(std::stod(field(8)), p.x(0));
  EXPECT_THAT(csv, HasSubstr("\nbrute_force,,"));
}

TEST(SweepReport, TheTextSaysEachBranchTheFlipAndTheBruteForceRuns) {
  analysis::SweepSettings s;
  const auto r = flip_sweep(s);
  const std::string text = sweep_report(r);
  EXPECT_THAT(text, StartsWith("branch 0: period 1, "));
  EXPECT_THAT(text, HasSubstr("\nbranch 1: period 2, "));
  EXPECT_THAT(text, HasSubstr("\nbifurcations:\n  flip "));
  EXPECT_THAT(text, HasSubstr("period 1 -> 2  multiplier -1 + 0i\n"));  // significant digits, not fixed ones
  // 4 kept sections are too few to tell a period: one run of samples over the whole range.
  EXPECT_THAT(text, HasSubstr("\nbrute force:\n  no period <= 16 (chaotic or not settled): -0.1 .. 0.1\n"
                              "  walks at every slope\n"));
  EXPECT_THAT(text, HasSubstr(std::to_string(r.strides) + " strides simulated\n"));
}

}  // namespace
}  // namespace pdw::io
