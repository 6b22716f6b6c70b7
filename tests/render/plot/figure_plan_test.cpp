#include "render/plot/figure_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "plot_test_support.hpp"
#include "render/plot/csv_table.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

PlotInputs fixture_inputs(const test::TempDir& dir) {
  test::write_fixture_outputs(dir.path());
  const auto read = [&](const char* name) {
    return SourceText{(dir.path() / name).string(), test::read_text(dir.path() / name)};
  };
  return {read("gait.json"), read("return_map.csv"), read("trajectory.csv"), read("events.csv"),
          read("evolution.csv"), read("sweep.json")};
}

std::vector<std::string> names(const FigurePlan& plan) {
  std::vector<std::string> out;
  for (const auto& f : plan.figures) out.push_back(f.name);
  return out;
}

const Figure& figure(const FigurePlan& plan, const std::string& name) {
  for (const auto& f : plan.figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

TEST(PlanFigures, CompleteOutputsGiveEveryFigureWithoutWarnings) {
  test::TempDir dir;
  const FigurePlan plan = plan_figures(fixture_inputs(dir), FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("return_map_period", "return_map_theta", "return_map_theta_prime",
                                       "return_map_phi", "step_period", "step_length", "hip_height",
                                       "phase_hip", "phase_knees", "evolution_fitness", "evolution_steps",
                                       "bifurcation", "bifurcation_theta", "multipliers"));
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
  EXPECT_TRUE(plan.skipped.empty()) << plan.skipped.front();
}

TEST(PlanFigures, FixedPointFromGaitJsonIsMarkedOnTheIdentityLine) {
  test::TempDir dir;
  const FigurePlan plan = plan_figures(fixture_inputs(dir), FigureOptions{});
  EXPECT_THAT(figure(plan, "return_map_theta_prime").data, HasSubstr("# index 3: fixed point: x(n) x(n+1)\n-1.2 -1.2\n"));
  EXPECT_THAT(figure(plan, "return_map_theta_prime").script, HasSubstr("set title 'Return map: theta'''"));
  EXPECT_THAT(figure(plan, "return_map_phi").data, HasSubstr("fixed point: x(n) x(n+1)\n0.6 0.6\n"));
}

TEST(PlanFigures, StepPeriodMapMarksTheLastConvergedPairsOfAPeriodKGait) {
  test::TempDir dir;
  const auto in = fixture_inputs(dir);
  const auto table = CsvTable::parse(in.return_map_csv->text, "r");
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  // period = 1 in gait.json: the one mark is the last converged pair of return_map.csv.
  EXPECT_THAT(figure(plan, "return_map_period").data,
              HasSubstr("# index 3: limit cycle (last 1 converged): x(n) x(n+1)\n" +
                        number(table.numbers("period_n").back()) + " " +
                        number(table.numbers("period_n1").back()) + "\n"));
}

TEST(PlanFigures, HeelStrikesAreMarkedAtTheInterpolatedHipHeight) {
  test::TempDir dir;
  const auto in = fixture_inputs(dir);
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  const auto traj = CsvTable::parse(in.trajectory_csv->text, "t");
  const double h = interpolate(traj.numbers("t"), traj.numbers("hip_z"), 0.3);
  EXPECT_THAT(figure(plan, "hip_height").data, HasSubstr("heel strikes: t hip_height\n0.05 "));
  EXPECT_THAT(figure(plan, "hip_height").data, HasSubstr("\n0.3 " + number(h) + "\n"));
}

// The plotted time range of a figure against time: the first column of its first data block.
std::pair<double, double> plotted_time(const Figure& f) {
  std::istringstream rows(f.data);
  std::string row;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  while (std::getline(rows, row) && !(row.empty() && lo <= hi)) {
    if (row.empty() || row[0] == '#') continue;
    const double t = std::stod(row);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {lo, hi};
}

// pdw run's 300-step walk drew its hip height as one solid block (1,300 time units of 300 steps):
// no figure against time draws more than readable_steps steps, whatever the walk's length, and
// says which part of the walk it is.
TEST(PlanFigures, NoFigureAgainstTimeDrawsMoreThanAReadableNumberOfSteps) {
  const double period = 4.3;  // of the main job's walker
  std::ostringstream traj, events;
  traj << "t,hip_z\n";
  events << "t,kind\n";
  for (int k = 0; k <= 300 * 43; ++k) {
    const double t = 0.1 * k;
    traj << t << "," << 1.6 + 0.07 * std::fabs(std::sin(M_PI * t / period)) << "\n";
  }
  for (int n = 1; n <= 300; ++n) events << n * period << ",heel_strike\n";
  PlotInputs in;
  in.trajectory_csv = SourceText{"trajectory.csv", traj.str()};
  in.events_csv = SourceText{"events.csv", events.str()};
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  int against_time = 0;
  for (const Figure& f : plan.figures) {
    if (f.script.find("set xlabel 'time'") == std::string::npos) continue;
    ++against_time;
    const auto [from, to] = plotted_time(f);
    EXPECT_LE((to - from) / period, readable_steps + 1.0) << f.name << " draws " << from << " .. " << to;
    EXPECT_GE((to - from) / period, readable_steps - 1.0) << f.name;
    EXPECT_THAT(f.script, HasSubstr("the last 10 of 300 steps")) << f.name;
  }
  EXPECT_EQ(against_time, 1);  // hip_height
  // A walk of readable_steps or fewer is drawn whole, without a window in its title.
  std::ostringstream short_traj;
  short_traj << "t,hip_z\n0,1.6\n4,1.67\n8.6,1.6\n";
  in.trajectory_csv = SourceText{"trajectory.csv", short_traj.str()};
  in.events_csv = SourceText{"events.csv", "t,kind\n4.3,heel_strike\n8.6,heel_strike\n"};
  const FigurePlan short_plan = plan_figures(in, FigureOptions{});
  const Figure& whole = figure(short_plan, "hip_height");
  EXPECT_EQ(plotted_time(whole), (std::pair<double, double>{0, 8.6}));
  EXPECT_THAT(whole.script, HasSubstr("set title 'Hip height'"));
}

TEST(PlanFigures, LimitCycleStartsAtTheHeelStrikeThatEndsTheTransient) {
  test::TempDir dir;
  const FigurePlan plan = plan_figures(fixture_inputs(dir), FigureOptions{});
  // transient_steps = 4 and heel strikes at 0.05 + 0.25 k: the cycle starts at t = 0.8 (sample 80).
  const std::string& data = figure(plan, "phase_hip").data;
  const auto transient = data.substr(0, data.find("\n\n\n") + 1);
  EXPECT_EQ(std::count(transient.begin(), transient.end(), '\n'), 1 + 80);
  EXPECT_THAT(data, HasSubstr("# index 1: hip limit cycle: angle rate\n"));
}

TEST(PlanFigures, AbsentInputsAreSkippedAndListed) {
  test::TempDir dir;
  auto in = fixture_inputs(dir);
  PlotInputs only_evolution;
  only_evolution.evolution_csv = in.evolution_csv;
  const FigurePlan plan = plan_figures(only_evolution, FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("evolution_fitness", "evolution_steps"));
  EXPECT_THAT(plan.skipped, ElementsAre("return maps: no return_map.csv", "step period, step length: no gait.json",
                                        "hip height, phase portraits: no trajectory.csv",
                                        "bifurcation, multipliers: no sweep.json"));
}

TEST(PlanFigures, MissingColumnsLeaveOutCurvesWithAWarning) {
  PlotInputs in;
  in.evolution_csv = SourceText{"run/evolution.csv", "generation,best\n0,1\n1,2\n"};
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("evolution_fitness"));
  EXPECT_THAT(plan.warnings, ElementsAre("run/evolution.csv: no column 'stage': stage boundaries not marked",
                                         "run/evolution.csv: no column 'mean': curve 'mean' left out",
                                         "run/evolution.csv: no column 'best_steps': curve 'best walker' left out"));
  EXPECT_THAT(plan.figures[0].script, Not(HasSubstr("'mean'")));
}

TEST(PlanFigures, SeriesWithoutAFiniteValueAreSkippedNotHandedToGnuplot) {
  PlotInputs in;
  in.gait_json = SourceText{"g.json", R"({"step_periods": [], "step_lengths": [0.3]})"};
  in.evolution_csv = SourceText{"e.csv", "generation,best,mean\n0,1,nan\n1,2,nan\n"};
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("step_length", "evolution_fitness"));
  EXPECT_THAT(plan.skipped, ::testing::Contains("step period: 'step_periods' has no finite value in g.json"));
  EXPECT_THAT(plan.warnings, ::testing::Contains("e.csv: column 'mean' has no finite value: curve 'mean' left out"));
}

TEST(PlanFigures, StageNamesJoinTheStageNumberInBoundaryLabels) {
  PlotInputs in;
  in.evolution_csv = SourceText{"e.csv",
                                "generation,stage,stage_name,best,mean,best_steps\n"
                                "0,0,short,1,0.5,2\n1,0,short,2,1,3\n2,1,\"long, 60 s\",3,2,4\n"};
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  ASSERT_EQ(plan.figures.size(), 2u);
  EXPECT_THAT(plan.figures[0].script, HasSubstr("set label 1 'stage 0 (short)' at 0,"));
  EXPECT_THAT(plan.figures[0].script, HasSubstr("set label 2 'stage 1 (long, 60 s)' at 1.5,"));
  EXPECT_TRUE(plan.warnings.empty());
}

TEST(PlanFigures, ReturnMapCoordinatesComeFromTheHeaderWithoutGaitJson) {
  PlotInputs in;
  in.return_map_csv = SourceText{"r.csv", "n,transient,period_n,period_n1,a_n,a_n1,b_n,b_n1\n0,1,1,2,3,4,5,6\n"};
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("return_map_period", "return_map_a", "return_map_b"));
  EXPECT_THAT(plan.figures[1].data, Not(HasSubstr("fixed point")));
}

TEST(PlanFigures, MalformedCsvFailsItsFiguresNamingFileAndLineAndTheOthersArePlanned) {
  PlotInputs in;
  in.trajectory_csv = SourceText{"run/trajectory.csv", "t,hip_z\n0,0.9\n0.01,0.9,7\n"};
  in.evolution_csv = SourceText{"run/evolution.csv", "generation,stage,best,mean\n0,0,1,0.5\n1,0,2,1\n"};
  FigurePlan plan = plan_figures(in, FigureOptions{});
  EXPECT_THAT(plan.failures, ElementsAre("hip height, phase portraits: run/trajectory.csv:3: 3 fields, but the header has 2"));
  EXPECT_THAT(names(plan), ElementsAre("evolution_fitness"));
  in.trajectory_csv = SourceText{"run/trajectory.csv", "t,hip_z\n0,0.9\n0.01,x\n"};
  plan = plan_figures(in, FigureOptions{});
  ASSERT_EQ(plan.failures.size(), 1u);
  EXPECT_THAT(plan.failures[0], HasSubstr("run/trajectory.csv:3: column 'hip_z' (field 2): 'x' is not a number"));
  // A stage name with a line break, as evolution.csv quotes it (RFC 4180), is read, not an error.
  in.trajectory_csv.reset();
  in.evolution_csv = SourceText{"run/evolution.csv", "generation,stage,stage_name,best,mean\n0,0,\"walk\nfast\",1,0.5\n"};
  plan = plan_figures(in, FigureOptions{});
  EXPECT_TRUE(plan.failures.empty()) << plan.failures.front();
  EXPECT_THAT(names(plan), ElementsAre("evolution_fitness"));
}

TEST(Interpolate, LinearInsideClampedOutside) {
  const std::vector<double> x{0, 1, 2}, y{0, 10, 30};
  EXPECT_EQ(interpolate(x, y, 0.5), 5);
  EXPECT_EQ(interpolate(x, y, 1.5), 20);
  EXPECT_EQ(interpolate(x, y, 1), 10);
  EXPECT_EQ(interpolate(x, y, -1), 0);
  EXPECT_EQ(interpolate(x, y, 3), 30);
}

}  // namespace
}  // namespace pdw::plot

namespace pdw::plot {
namespace {

// Each model's trajectory figures come from its own columns: a rimless wheel's trajectory
// (models/rimless: t, hub_y, hub_z, theta, omega, spoke, energy) gives the hub's height and the
// stance spoke's portrait, without warnings about the legs it does not have.
TEST(PlanFigures, ARimlessWheelsTrajectoryGivesItsHubHeightAndSpokePortrait) {
  PlotInputs in;
  in.trajectory_csv = SourceText{"w/trajectory.csv",
                                 "t,hub_y,hub_z,theta,omega,spoke,energy\n"
                                 "0,0,0.92,-0.39,1.1,0,1\n0.1,0.1,0.95,-0.25,1.2,0,1\n0.2,0.2,0.96,0.1,1.0,0,1\n"};
  in.events_csv = SourceText{"w/events.csv", "t,kind,leg\n0.1,heel_strike,1\n"};
  const FigurePlan plan = plan_figures(in, FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("hub_height", "phase_spoke"));
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
  EXPECT_THAT(figure(plan, "hub_height").data, HasSubstr("# index 1: heel strikes: t hub_height\n0.1 0.95\n"));
  EXPECT_THAT(figure(plan, "hub_height").script, HasSubstr("set title 'Hub height'"));
  EXPECT_THAT(figure(plan, "phase_spoke").data, HasSubstr("stance spoke: angle rate\n-0.39 1.1\n"));
}

// The compass gait's knees are locked (0 throughout): no knee portrait, listed as skipped; a
// trajectory of sections with no body (the simplest walker's) has no body height, also listed.
TEST(PlanFigures, AnAngleThatNeverMovesIsNoCurveAndNoBodyIsNoHeight) {
  PlotInputs in;
  in.trajectory_csv = SourceText{"c/trajectory.csv",
                                 "t,hip_z,hip_angle,hip_rate,knee0,knee0_rate,knee1,knee1_rate\n"
                                 "0,0.9,0.1,1,0,0,0,0\n0.1,0.91,0.2,0.9,0,0,0,0\n"};
  FigurePlan plan = plan_figures(in, FigureOptions{});
  EXPECT_THAT(names(plan), ElementsAre("hip_height", "phase_hip"));
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
  EXPECT_THAT(plan.skipped, ::testing::Contains("phase_knees: knee 0 does not move in c/trajectory.csv: left out"));
  EXPECT_THAT(plan.skipped, ::testing::Contains("phase_knees: no angle moves in c/trajectory.csv"));

  in.trajectory_csv = SourceText{"s/trajectory.csv", "t,theta,theta_dot,phi,phi_dot,energy\n0,0.2,-0.2,0.4,0,1\n"};
  plan = plan_figures(in, FigureOptions{});
  EXPECT_TRUE(plan.figures.empty());
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
  EXPECT_THAT(plan.skipped, ::testing::Contains("body height: no column 'hip_z' or 'hub_z' in s/trajectory.csv"));
}

}  // namespace
}  // namespace pdw::plot
