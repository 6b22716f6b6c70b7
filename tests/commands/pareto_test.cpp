// pdw pareto (src/commands/pareto.hpp, search/mass_pareto.hpp, search/near_zero_slope.hpp): the
// NSGA-II front is the same for the same seed (on 1 or 2 threads) and another for another seed; the
// front is non-dominated and dominates every other feasible evaluation; every steady gait's cost of
// transport at the slope is sin γ (energetics); bad settings and files are refused naming them;
// and the low end of a branch is found to 1e-6 where a closed form has it (the rimless wheel,
// whose period-1 gait stops where the hub no longer vaults over its stance spoke).
#include <gtest/gtest.h>

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "commands/failure.hpp"
#include "commands/pareto.hpp"
#include "io/walker_file.hpp"
#include "models/rimless/rimless_wheel.hpp"
#include "search/mass_pareto.hpp"
#include "search/near_zero_slope.hpp"

namespace pdw {
namespace {

Walker shipped(const std::string& name) {
  return io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/" + name + ".json", true).walker;
}

// A small search that finds gaits: two shipped walkers at 0.1 and their clones; the cost at the slope
// (no descent), so it stays quick.
search::MassParetoSettings small_search() {
  search::MassParetoSettings s;
  s.start_from = {shipped("slope0.1-push"), shipped("evolved-quick-slope0.1")};
  s.cost = search::Cost::at_slope;
  s.clone_sigma = 0.01;
  s.walk_steps = 60;
  s.population = 8;
  s.generations = 1;
  return s;
}

bool dominates(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
}

TEST(MassPareto, TheFrontIsTheSameForTheSameSeedOnAnyThreadsAndAnotherForAnotherSeed) {
  search::MassParetoSettings s = small_search();
  const search::MassParetoResult one = search::mass_pareto(s);
  s.threads = 2;
  const search::MassParetoResult two = search::mass_pareto(s);
  ASSERT_EQ(one.evaluations.size(), two.evaluations.size());
  ASSERT_FALSE(one.front.empty());
  EXPECT_EQ(one.front, two.front);
  for (std::size_t i = 0; i < one.evaluations.size(); ++i) {
    EXPECT_EQ(one.evaluations[i].genome, two.evaluations[i].genome) << i;
    EXPECT_EQ(one.evaluations[i].objectives, two.evaluations[i].objectives) << i;  // bit for bit
  }
  s.seed = 2;
  const search::MassParetoResult other = search::mass_pareto(s);
  ASSERT_EQ(other.evaluations.size(), one.evaluations.size());
  // The seeds themselves (the first two) are the same walkers; their clones are not.
  EXPECT_EQ(other.evaluations[0].genome, one.evaluations[0].genome);
  EXPECT_NE(other.evaluations[2].genome, one.evaluations[2].genome);
}

TEST(MassPareto, TheFrontIsNonDominatedAndEveryGaitCostsSinGammaAtTheSlope) {
  const search::MassParetoSettings s = small_search();
  const search::MassParetoResult r = search::mass_pareto(s);
  ASSERT_GE(r.front.size(), 1u);
  int feasible = 0;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    const search::MassPoint& p = r.evaluations[i];
    if (!p.feasible) {
      EXPECT_GT(p.objectives[0], 1.0) << p.failure;  // behind every gait
      continue;
    }
    ++feasible;
    // The impacts dissipate what the slope gives: c_t = sin γ on every steady gait, whatever the masses.
    EXPECT_NEAR(p.cost_of_transport, std::sin(s.slope), 1e-9) << i;
    EXPECT_LT(p.max_multiplier, 1.0);
    bool on_front = false, dominated = false;
    for (std::size_t f : r.front) {
      on_front = on_front || f == i;
      dominated = dominated || dominates(r.evaluations[f].objectives, p.objectives) ||
                  (f != i && r.evaluations[f].objectives == p.objectives);
    }
    EXPECT_TRUE(on_front || dominated) << "evaluation " << i << " is neither on the front nor behind it";
  }
  EXPECT_GE(feasible, 2);  // the two seeds walk
  for (std::size_t a : r.front)
    for (std::size_t b : r.front) EXPECT_FALSE(dominates(r.evaluations[a].objectives, r.evaluations[b].objectives));
  for (std::size_t i = 1; i < r.front.size(); ++i)
    EXPECT_LT(r.evaluations[r.front[i - 1]].objectives[0], r.evaluations[r.front[i]].objectives[0]);
}

TEST(MassPareto, NonDominatedKeepsTheLowerLeftStaircase) {
  const std::vector<std::array<double, 2>> points{{3, 1}, {1, 3}, {2, 2}, {2, 3}, {3, 3}, {1, 3}, {4, 0.5}};
  EXPECT_EQ(search::non_dominated(points), (std::vector<std::size_t>{1, 2, 0, 6}));
}

TEST(MassPareto, BadSettingsAndFilesAreRefusedNamingThem) {
  const auto refused = [](const commands::ParetoRequest& r, const std::string& words) {
    try {
      commands::pareto(r);
      ADD_FAILURE() << "accepted; expected a refusal saying " << words;
    } catch (const commands::Failure& e) {
      EXPECT_EQ(e.kind, commands::Failure::Kind::bad_request);
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  commands::ParetoRequest r;
  r.settings.population = 10;
  refused(r, "population = 10, expected a multiple of 4");
  r = {};
  r.settings.slope = 0.7;
  refused(r, "slope = 0.7, expected in (0, 0.5) rad");
  r = {};
  r.cost = "cheap";
  refused(r, "cost 'cheap': expected lowest_slope or at_slope");
  r = {};
  r.start_from = {"/nonexistent/walker.json"};
  refused(r, "start_from /nonexistent/walker.json");
  r = {};
  r.settings.low_end.tolerance = 0.1;
  refused(r, "low-end tolerance = 0.1, expected in (0, low-end step]");
}

// The rimless wheel's period-1 gait: ω*² = cot² 2α · 4 (g/l) sin α sin γ just after an impact; the
// hub vaults over its stance spoke (from θ = −α to the vertical θ = −γ) only while
// ½ ω*² > (g/l)(1 − cos(α − γ)), so the gait ends at the slope where they are equal: 0.0682295 for 8 spokes.
TEST(NearZeroSlope, TheRimlessWheelsGaitEndsWhereTheClosedFormSays) {
  models::rimless::RimlessWheel w;
  const double a = std::numbers::pi / w.spokes;
  const auto margin = [&](double g) { return 2.0 * std::sin(a) * std::sin(g) / std::pow(std::tan(2.0 * a), 2) - (1.0 - std::cos(a - g)); };
  boost::uintmax_t iterations = 100;
  const auto bracket = boost::math::tools::toms748_solve(margin, 0.01, 0.08, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double closed_form = 0.5 * (bracket.first + bracket.second);
  ASSERT_NEAR(closed_form, 0.0682295, 1e-7);
  Eigen::VectorXd guess(1);
  guess << std::sqrt(4.0 * w.gravity / w.spoke_length * std::sin(a) * std::sin(w.slope)) / std::tan(2.0 * a);
  search::LowEndSettings settings;
  settings.tolerance = 1e-8;
  const search::LowEnd end = search::low_end_of_branch(models::rimless::rimless_family(w), w.slope, guess, 1, settings);
  ASSERT_TRUE(end.found) << end.why;
  EXPECT_FALSE(end.reached_floor);
  EXPECT_NEAR(end.slope, closed_form, 1e-6);
  EXPECT_GE(end.slope, closed_form - 1e-9);  // the orbit exists where it is reported
  EXPECT_LT(end.lost_at, end.slope);
  EXPECT_NEAR(end.max_multiplier, std::pow(std::cos(2.0 * a), 2), 1e-6);  // cos² 2α at any slope (docs/certify.md)
  // Its cost of transport there is the slope's: energy lost per cycle / (m g distance) = sin γ.
  EXPECT_NEAR(end.cycle_energy_lost / (w.hub_mass * w.gravity * end.cycle_length), std::sin(end.slope), 1e-9);
  EXPECT_THROW(search::low_end_of_branch(models::rimless::rimless_family(w), w.slope, guess, 0, settings), std::invalid_argument);
}

}  // namespace
}  // namespace pdw
