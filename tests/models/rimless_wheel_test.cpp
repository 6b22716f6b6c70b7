// The rimless wheel (src/models/rimless): energy kept by the flow, the closed forms of its stride
// (Coleman, Chatterjee & Ruina 1997) and of its period-1 gait, its step period against an
// independent quadrature, its exact Jacobian, and its walker file's errors.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>

#include "analysis/gait_analysis.hpp"
#include "io/walker_file.hpp"
#include "models/registry.hpp"
#include "models/rimless/rimless_model.hpp"
#include "models/rimless/rimless_wheel.hpp"

namespace {

using namespace pdw::models;
using rimless::RimlessWheel;

const std::string wheel_file = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/rimless-wheel.json";

double alpha(const RimlessWheel& w) { return std::numbers::pi / w.spokes; }
// ω* = cot 2α · √(4 (g/l) sin α sin γ): the post-impact rate of the period-1 gait.
double closed_form_rate(const RimlessWheel& w) {
  const double a = alpha(w);
  return std::sqrt(4.0 * w.gravity / w.spoke_length * std::sin(a) * std::sin(w.slope)) / std::tan(2.0 * a);
}
// ω+ of the next impact from ω+ of this one: energy over the stance, then the impact.
double closed_form_next(const RimlessWheel& w, double omega) {
  const double a = alpha(w);
  return std::cos(2.0 * a) * std::sqrt(omega * omega + 4.0 * w.gravity / w.spoke_length * std::sin(a) * std::sin(w.slope));
}
// The stance from θ = −α to α with θ' = √(ω² + 2 (g/l)(cos(γ − α) − cos(θ + γ))) by energy, its
// time ∫ dθ / θ' by adaptive Gauss–Kronrod: no ODE integration, no event location.
double quadrature_period(const RimlessWheel& w, double omega) {
  const double a = alpha(w), k = w.gravity / w.spoke_length;
  const auto inverse_rate = [&](double theta) {
    return 1.0 / std::sqrt(omega * omega + 2.0 * k * (std::cos(w.slope - a) - std::cos(theta + w.slope)));
  };
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(inverse_rate, -a, a, 15, 1e-15);
}

TEST(RimlessWheel, TheShippedFileIsTheWheelOfTheIssue) {
  const rimless::WheelFile f = rimless::parse(nlohmann::json::parse(R"({"model": "rimless_wheel", "spokes": 8, "spoke_length": 1,
      "hub_mass": 1, "gravity": 9.81, "slope": 0.08, "start": {"omega": 1.5}})"), "<string>");
  const auto m = open_walker_file(wheel_file);
  EXPECT_EQ(m->name(), "rimless_wheel");
  EXPECT_EQ(m->slope(), 0.08);
  EXPECT_EQ(m->section_coordinates(), std::vector<std::string>{"omega"});
  ASSERT_TRUE(m->start());
  EXPECT_EQ((*m->start())(0), f.start_omega);
  EXPECT_EQ(m->parameters().at(0).name, "spokes");
  EXPECT_EQ(m->parameters().at(0).value, 8.0);
}

TEST(RimlessWheel, TheFlowKeepsTheEnergyAndEachImpactLosesWhatTheClosedFormSays) {
  const auto m = open_walker_file(wheel_file);
  // The walk ends at its 5th impact: the rows show the first 4.
  const Trajectory t = m->simulate({.max_steps = 5, .sample_interval = 0.005});
  ASSERT_EQ(t.steps, 5);
  ASSERT_EQ(t.columns.back(), "energy");
  ASSERT_EQ(t.columns.at(5), "spoke");
  ASSERT_GT(t.rows.size(), 100u);
  double lost = 0.0;
  int strides_seen = 0;
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    if (t.rows[i][5] == t.rows[i - 1][5]) {
      EXPECT_NEAR(t.rows[i].back(), t.rows[i - 1].back(), 1e-11) << "energy drifts in the flow at t = " << t.rows[i][0];
    } else {
      lost += t.rows[i - 1].back() - t.rows[i].back();
      ++strides_seen;
    }
  }
  ASSERT_EQ(strides_seen, 4);
  // Each impact keeps cos² 2α of the kinetic energy ½ m l² ω−²; ω− from the energy of the stance.
  const RimlessWheel w;  // the file's wheel: n 8, l 1, m 1, g 9.81, γ 0.08
  double omega = 1.5, expected = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double before = closed_form_next(w, omega) / std::cos(2.0 * alpha(w));
    expected += 0.5 * before * before * (1.0 - std::pow(std::cos(2.0 * alpha(w)), 2));
    omega = closed_form_next(w, omega);
  }
  EXPECT_NEAR(lost, expected, 1e-9);
}

TEST(RimlessWheel, OneStrideIsTheClosedFormWithItsExactJacobian) {
  for (const RimlessWheel& w : {RimlessWheel{}, RimlessWheel{.spokes = 6, .spoke_length = 0.7, .gravity = 9.81, .slope = 0.2},
                               RimlessWheel{.spokes = 12, .spoke_length = 1.3, .gravity = 1.0, .slope = 0.05}})
    for (double omega : {1.3, 2.0, 3.0}) {  // each fast enough to pass over the stance spoke
      const auto o = rimless::rimless_stride(w, Eigen::VectorXd::Constant(1, omega));
      ASSERT_TRUE(o.ok) << o.failure;
      const double next = closed_form_next(w, omega);
      EXPECT_NEAR(o.next(0), next, 1e-12 * next);
      // d ω_next / d ω = cos² 2α · ω / ω_next, by the closed form's derivative.
      EXPECT_NEAR(o.jacobian(0, 0), std::pow(std::cos(2.0 * alpha(w)), 2) * omega / next, 1e-10);
      EXPECT_NEAR(o.period, quadrature_period(w, omega), 1e-11);
      EXPECT_NEAR(o.step_length, 2.0 * w.spoke_length * std::sin(alpha(w)), 1e-15);
    }
}

TEST(RimlessWheel, AnalyseFindsTheClosedFormGaitAndMultiplierTo1e9) {
  const auto m = open_walker_file(wheel_file);
  const Walk walk = m->walk(80);
  const pdw::analysis::GaitAnalysis a = pdw::analysis::analyse_gait(walk.series, &walk.map, m->analysis_defaults(),
                                                                    walk.exact ? &*walk.exact : nullptr);
  ASSERT_EQ(a.period, 1);
  ASSERT_TRUE(a.fixed_point && a.fixed_point->converged) << (a.fixed_point ? a.fixed_point->failure : "no Newton");
  EXPECT_EQ(a.fixed_point->jacobian_method, pdw::analysis::JacobianMethod::exact);
  const RimlessWheel w;
  const double omega = closed_form_rate(w);
  EXPECT_NEAR(a.fixed_point->fixed_point(0), omega, 1e-9);
  ASSERT_TRUE(a.multipliers && a.multipliers->ok);
  EXPECT_NEAR(a.multipliers->values[0].real(), std::pow(std::cos(2.0 * alpha(w)), 2), 1e-9);
  EXPECT_NEAR(a.multipliers->values[0].imag(), 0.0, 1e-15);
  EXPECT_NEAR(a.fixed_point->cycle_time, quadrature_period(w, omega), 1e-9);
  EXPECT_TRUE(a.stable);
}

TEST(RimlessWheel, AWheelTooSlowToPassOverItsSpokeRollsBack) {
  const RimlessWheel w;
  const auto o = rimless::rimless_stride(w, Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.failure.find("rolls back"), std::string::npos) << o.failure;
}

void expect_file_error(const std::string& text, const std::string& words) {
  try {
    parse_walker_model(text, "wheel.json");
    ADD_FAILURE() << "no error for " << text;
  } catch (const pdw::io::WalkerFileError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wheel.json"), std::string::npos) << e.what();
  }
}

TEST(RimlessWheel, FileErrorsNameTheKeyTheValueAndWhatWasExpected) {
  const std::string tail = R"("gravity": 9.81, "slope": 0.08, "start": {"omega": 1.5}})";
  const std::string head = R"({"model": "rimless_wheel", )";
  expect_file_error(head + R"("spoke_length": 1, "hub_mass": 1, )" + tail, "missing key 'spokes'");
  expect_file_error(head + R"("spokes": 2, "spoke_length": 1, "hub_mass": 1, )" + tail, "'spokes' is 2, expected an integer in [3, 1000]");
  expect_file_error(head + R"("spokes": 8.5, "spoke_length": 1, "hub_mass": 1, )" + tail, "'spokes' is 8.5");
  expect_file_error(head + R"("spokes": 8, "spoke_length": -1, "hub_mass": 1, )" + tail, "'spoke_length' is -1, expected a number > 0 [m]");
  expect_file_error(head + R"("spokes": 8, "spoke_length": 1, "hub_mass": 0, )" + tail, "'hub_mass' is 0");
  expect_file_error(head + R"("spokes": 8, "spoke_length": 1, "hub_mass": 1, "spoke_mass": 1, )" + tail, "unknown key 'spoke_mass'");
  expect_file_error(head + R"("spokes": 8, "spoke_length": 1, "hub_mass": 1, "gravity": 9.81, "slope": 0, "start": {"omega": 1}})",
                    "'slope' is 0, expected 0 < slope < pi/2");
  expect_file_error(head + R"("spokes": 8, "spoke_length": 1, "hub_mass": 1, "gravity": 9.81, "slope": 0.08, "start": {"omega": -1}})",
                    "'start.omega' is -1");
  expect_file_error(head + R"("spokes": 8, "spoke_length": 1, "hub_mass": 1, "gravity": 9.81, "slope": 0.08})", "missing object 'start'");
  expect_file_error(R"({"model": "rimless", "spokes": 8})", "'model' is \"rimless\", expected one of");
}

}  // namespace
