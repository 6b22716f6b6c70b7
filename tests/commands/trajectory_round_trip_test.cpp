// pdw simulate --section-rows, then pdw analyse --trajectory on its trajectory.csv: the compass gait's
// sections cut from the file are the exact model's own, so the period and the fixed point are
// pdw analyse WALKER's, and the multipliers estimated from the transient's decay are near the exact
// ones.  Without --section-rows the file is as it always was.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <filesystem>

#include "commands/analyse.hpp"
#include "commands/analyse_data.hpp"
#include "commands/simulate.hpp"
#include "commands_test_support.hpp"
#include "analysis/trajectory_sections.hpp"
#include "io/data_table_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pdw::commands;

const int steps = 100;

fs::path simulated(bool section_rows, const std::string& name, const std::string& walker = "compass-gait.json",
                   int walk = steps) {
  SimulateRequest r;
  r.walker.file = pdw_test::walkers + walker;
  r.sim.max_steps = walk;
  r.section_rows = section_rows;
  r.out = fs::temp_directory_path() / "pdw_trajectory_round_trip" / name;
  simulate(r);
  return r.out / "trajectory.csv";
}

std::complex<double> multiplier(const nlohmann::json& j, std::size_t i) {
  return {j.at("floquet_multipliers").at(i).at(0).get<double>(), j.at("floquet_multipliers").at(i).at(1).get<double>()};
}

TEST(TrajectoryRoundTrip, CompassGaitSectionsFromTrajectoryCsvAreTheModels) {
  AnalyseRequest m;
  m.walker.file = pdw_test::walkers + "compass-gait.json";
  m.steps = steps;
  const nlohmann::json model = analyse(m).gait;

  AnalyseDataRequest d;
  d.trajectory = simulated(true, "rows");
  d.event = "heel_strikes switches up";
  // The locked knee's coordinates are 0 throughout: columns without dynamics.
  d.columns = {"stance_thigh", "swing_thigh", "stance_thigh_rate", "swing_thigh_rate"};
  const AnalyseDataResult data = analyse_data(d);
  const std::vector<int> in_model = {0, 1, 3, 4};  // of stance_thigh, swing_thigh, swing_knee, and their rates

  // Section k of the file is the walk's section k + 1 (the start is the walk's first), bit for bit.
  const auto& sections = data.sections->gait.series.sections;
  ASSERT_EQ(sections.size(), static_cast<std::size_t>(steps));
  for (std::size_t k = 0; k < sections.size(); ++k) {
    for (std::size_t i = 0; i < in_model.size(); ++i)
      ASSERT_EQ(sections[k](static_cast<Eigen::Index>(i)), model.at("sections").at(k + 1).at(in_model[i]).get<double>())
          << "section " << k << ", " << d.columns[i];
    ASSERT_EQ(data.sections->gait.series.heel_strike_times[k], model.at("heel_strike_times").at(k + 1).get<double>());
  }

  EXPECT_EQ(data.gait.at("period"), 1);
  EXPECT_EQ(model.at("period"), 1);
  EXPECT_TRUE(data.gait.at("stable").get<bool>());
  for (std::size_t i = 0; i < in_model.size(); ++i)
    EXPECT_NEAR(data.gait.at("fixed_point").at(i).get<double>(), model.at("fixed_point").at(in_model[i]).get<double>(), 1e-6);

  // Noise-free: the estimate is the transient's decay, without a bootstrap interval.  The exact
  // dominant pair is -0.2022 +- 0.5434i (|lambda| 0.5798); the decay gives it to ~4e-3.
  EXPECT_EQ(data.gait.at("multiplier_estimate").at("bootstrap_samples"), 0);
  const std::complex<double> exact = multiplier(model, 0), estimate = multiplier(data.gait, 0);
  EXPECT_LT(std::min(std::abs(estimate - exact), std::abs(estimate - std::conj(exact))), 0.01)
      << "estimate " << estimate << ", exact " << exact;
  EXPECT_NEAR(std::abs(estimate), std::abs(exact), 0.01);

  // The file's extra rows are not equally spaced: the exponent is left out and says why.
  ASSERT_TRUE(data.lyapunov.has_value());
  EXPECT_FALSE(data.lyapunov->ok);
  EXPECT_NE(data.lyapunov->failure.find("equally spaced"), std::string::npos) << data.lyapunov->failure;
}

TEST(TrajectoryRoundTrip, OdeWalkerSectionsFromTrajectoryCsvAreItsWalks) {
  const auto table = pdw::io::read_data_table(simulated(true, "ode", "slope0.05-push.json", 12));
  AnalyseRequest m;
  m.walker.file = pdw_test::walkers + "slope0.05-push.json";
  m.steps = 12;
  const nlohmann::json model = analyse(m).gait;
  std::vector<std::string> columns;
  for (const auto& c : model.at("section_coordinates")) columns.push_back(c);
  const auto series = pdw::analysis::sections_from_trajectory(table, pdw::analysis::parse_section_event("heel_strikes switches up"), columns);
  // The gene walker starts from rest: its walk's first section is its first heel strike, as the file's.
  ASSERT_EQ(series.sections.size(), model.at("sections").size() - 1);
  for (std::size_t k = 0; k < series.sections.size(); ++k) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      ASSERT_EQ(series.sections[k](static_cast<Eigen::Index>(i)), model.at("sections").at(k).at(i).get<double>())
          << "section " << k << ", " << columns[i];
    // The row is the state after the impact's own step of 1e-6 dt (sim/simulate.hpp).
    ASSERT_NEAR(series.heel_strike_times[k], model.at("heel_strike_times").at(k).get<double>(), 1e-8);
  }
}

TEST(TrajectoryRoundTrip, WithoutSectionRowsTrajectoryCsvIsAsBefore) {
  const auto plain = pdw::io::read_data_table(simulated(false, "plain"));
  const auto rows = pdw::io::read_data_table(simulated(true, "rows"));
  ASSERT_EQ(plain.columns.size(), 18u);
  EXPECT_EQ(plain.columns.back(), "energy");
  ASSERT_EQ(rows.columns.size(), 27u);
  EXPECT_EQ(rows.columns[18], "heel_strikes");
  for (std::size_t c = 0; c < plain.columns.size(); ++c) EXPECT_EQ(rows.columns[c], plain.columns[c]);
  // One row more per heel strike; every plain row is in the file with rows, unchanged.
  ASSERT_EQ(rows.rows(), plain.rows() + steps);
  std::size_t r = 0;
  for (std::size_t p = 0; p < plain.rows(); ++p, ++r) {
    while (r < rows.rows() && rows.at(r, 0) != plain.at(p, 0)) ++r;
    ASSERT_LT(r, rows.rows()) << "plain row " << p << " is missing";
    for (std::size_t c = 0; c < plain.columns.size(); ++c) ASSERT_EQ(rows.at(r, c), plain.at(p, c)) << "row " << p;
  }
}

}  // namespace
