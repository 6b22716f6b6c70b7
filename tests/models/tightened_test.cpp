// Model::tightened: every model answers "the same model at tighter numerical settings" (what
// `pdw certify` checks a verdict against), says its settings in words, and leaves itself alone.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "models/registry.hpp"
#include "shared/walker_folder.hpp"

namespace {

using namespace pdw::models;

TEST(Tightened, EveryModelTightensItsOwnSettingsAndSaysSo) {
  const Tightening t{0.01, 0.5};
  const auto wheel = open_walker_file(pdw_test::shipped_walkers_dir + "rimless-wheel.json");
  EXPECT_EQ(wheel->numerical_settings(), "tolerances 1e-13, max step 0.01");
  EXPECT_EQ(wheel->tightened(t)->numerical_settings(), "tolerances 1e-15, max step 0.005");
  EXPECT_EQ(wheel->numerical_settings(), "tolerances 1e-13, max step 0.01");  // the original untouched

  const auto mechanism = open_walker_file(pdw_test::shipped_walkers_dir + "compass-gait.json");
  EXPECT_EQ(mechanism->numerical_settings(), "tolerances 1e-12, max step 0.05");
  EXPECT_EQ(mechanism->tightened(t)->numerical_settings(), "tolerances 1e-14, max step 0.025");

  const auto ode = open_walker_file(pdw_test::shipped_walkers_dir + "slope0.1-push.json");
  EXPECT_EQ(ode->numerical_settings(), "dt 0.001");
  EXPECT_EQ(ode->tightened(t)->numerical_settings(), "dt 0.0005");
  const auto exact = open_walker_file(pdw_test::shipped_walkers_dir + "slope0.1-push.json", {.model = "kneed"});
  EXPECT_EQ(exact->tightened(t)->numerical_settings(), "tolerances 1e-14, max step 0.025");

  const auto simplest = parse_walker_model(R"({"model": "simplest", "slope": 0.009})", "simplest.json");
  EXPECT_EQ(simplest->tightened(t)->numerical_settings(), "tolerances 1e-15, max step 0.025");
}

// The tighter model is the same model: its stride from the start agrees with the nominal one to
// the nominal tolerances, and its name, slope and start are the same.
TEST(Tightened, TheTighterModelIsTheSameModel) {
  for (const char* file : {"rimless-wheel.json", "compass-gait.json", "hsu-chen-kneed.json"}) {
    const auto nominal = open_walker_file(pdw_test::shipped_walkers_dir + file);
    const auto tight = nominal->tightened({});
    EXPECT_EQ(tight->name(), nominal->name()) << file;
    EXPECT_EQ(tight->slope(), nominal->slope()) << file;
    ASSERT_TRUE(nominal->start() && tight->start()) << file;
    EXPECT_EQ(*tight->start(), *nominal->start()) << file;
    const auto a = nominal->stride_map()(*nominal->start()), b = tight->stride_map()(*tight->start());
    ASSERT_TRUE(a.ok && b.ok) << file;
    EXPECT_LT((a.next - b.next).cwiseAbs().maxCoeff(), 1e-9) << file;
    EXPECT_NEAR(a.period, b.period, 1e-10) << file;
  }
}

}  // namespace
