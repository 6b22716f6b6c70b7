// pdw analyse --data / --trajectory as a function: a CSV of a known linear map's sections, a
// trajectory whose sections are found by an event, the exponent alone without one, and the
// requests and data it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "commands/analyse_data.hpp"
#include "commands_test_support.hpp"
#include "io/input_file.hpp"

namespace {

using pdw::commands::AnalyseDataRequest;
using pdw::commands::analyse_data;
namespace fs = std::filesystem;

fs::path folder() {
  const auto dir = fs::temp_directory_path() / "pdw_analyse_data_test";
  fs::create_directories(dir);
  return dir;
}

// x(n+1) = 0.5 x(n) + 0.2 y(n), y(n+1) = -0.3 x(n) + 0.4 y(n) + noise: eigenvalues 0.45 +- 0.24i.
fs::path linear_map_csv(int sections, const std::string& name) {
  const auto file = folder() / name;
  std::ofstream out(file);
  out << "time,x,y\n";
  std::mt19937_64 rng(11);
  std::normal_distribution<double> w(0.0, 1e-3);
  double x = 1.0, y = 2.0;
  out.precision(17);
  for (int n = 0; n < sections; ++n) {
    out << n * 0.8 << "," << x << "," << y << "\n";
    const double nx = 1.0 + 0.5 * (x - 1.0) + 0.2 * (y - 2.0) + w(rng), ny = 2.0 - 0.3 * (x - 1.0) + 0.4 * (y - 2.0) + w(rng);
    x = nx;
    y = ny;
  }
  return file;
}

TEST(AnalyseData, SectionsCsvGivesPeriodOneStableAndGaitJson) {
  AnalyseDataRequest r;
  r.data = linear_map_csv(400, "sections.csv");
  r.out = folder() / "out";
  const auto a = analyse_data(r);
  EXPECT_TRUE(a.verdict.periodic_and_stable()) << a.verdict.explanation();
  EXPECT_EQ(a.gait["period"], 1);
  EXPECT_EQ(a.gait["floquet_multipliers_estimated"], true);
  EXPECT_EQ(a.gait["multiplier_estimate"]["strides"], 399);
  const auto m = a.gait["floquet_multipliers"];
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(std::hypot(m[0][0].get<double>(), m[0][1].get<double>()), std::hypot(0.45, std::sqrt(0.0575)), 0.05);
  EXPECT_TRUE(a.gait["largest_lyapunov_exponent"].is_null());
  ASSERT_EQ(a.written.size(), 2u);
  EXPECT_TRUE(fs::exists(a.written[0]));
}

TEST(AnalyseData, FewerSectionsThanTheFitNeedsSaysHowMany) {
  AnalyseDataRequest r;
  r.data = linear_map_csv(15, "short.csv");
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { analyse_data(r); }, "15 sections; the analysis needs at least 21"));
}

TEST(AnalyseData, RequestsNamingNoOrTwoFilesAreRefused) {
  EXPECT_TRUE(pdw_test::IsBadRequest([] { analyse_data({}); }, "give one of data FILE or trajectory FILE"));
  AnalyseDataRequest r;
  r.data = "a.csv";
  r.event = "x crosses 0";
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { analyse_data(r); }, "event needs trajectory FILE"));
}

TEST(AnalyseData, BadFilesPassTheirErrorsThrough) {
  const auto file = folder() / "ragged.csv";
  std::ofstream(file) << "time,x\n0,1\n1\n";
  AnalyseDataRequest r;
  r.data = file;
  EXPECT_THROW(analyse_data(r), pdw::io::InputError);
  std::ofstream(file) << "time,x,y\n0,1,5\n1,2,5\n";
  EXPECT_THROW(analyse_data(r), std::invalid_argument);  // y is constant
}

// A noisy limit cycle sampled at dt 0.01; its sections where x crosses 0 upward.
fs::path cycle_trajectory(const std::string& name, double dt, int samples) {
  const auto file = folder() / name;
  std::ofstream out(file);
  out.precision(17);
  out << "time,x,y\n";
  for (int i = 0; i < samples; ++i) {
    const double t = i * dt;
    out << t << "," << std::sin(t) << "," << std::cos(t) * (1 + 0.01 * std::sin(7 * t)) << "\n";
  }
  return file;
}

TEST(AnalyseData, TrajectoryWithoutEventGetsTheExponentAlone) {
  AnalyseDataRequest r;
  r.trajectory = cycle_trajectory("cycle.csv", 0.05, 4000);
  const auto a = analyse_data(r);
  EXPECT_FALSE(a.sections);
  ASSERT_TRUE(a.lyapunov);
  EXPECT_TRUE(a.gait.contains("largest_lyapunov_exponent"));
  EXPECT_FALSE(a.gait.contains("period"));
}

TEST(AnalyseData, EventThatNeverFiresAndUnevenSamplesAreErrors) {
  AnalyseDataRequest r;
  r.trajectory = cycle_trajectory("cycle2.csv", 0.05, 400);
  r.event = "x crosses 5 up";
  EXPECT_THROW(analyse_data(r), std::invalid_argument);
  const auto uneven = folder() / "uneven.csv";
  std::ofstream(uneven) << "time,x,y\n0,1,2\n0.1,2,1\n0.3,1,2\n0.4,3,1\n";
  r.trajectory = uneven;
  r.event.clear();
  try {
    analyse_data(r);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the Lyapunov exponent needs equally spaced samples"), std::string::npos) << e.what();
  }
}

}  // namespace
