// `pdw certify` end to end: a walker that is not certified exits 1 naming the failed check, with
// certificate.json saying the same; bad input exits 2 naming the input.  (A walker that is
// certified: tests/evolve/certify_test.cpp, on the library function the command calls.)
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "shared/walker_folder.hpp"

namespace {

TEST(CmdCertify, AWalkerThatDoesNotSettleExitsOneNamingTheCheck) {
  const auto dir = pdw_test::scratch("pdw_cmd_certify_test");
  std::filesystem::remove_all(dir);
  const auto r = pdw_test::pdw("certify " + pdw_test::shipped_walkers_dir + "slope0.1-rest.json --steps 40 --out " + dir.string(), 600);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  periodic: ODE free walk of 40 steps: not periodic"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not certified: periodic:"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(pdw_test::read(dir / "certificate.json"));
  EXPECT_EQ(j.at("certified"), false);
  EXPECT_EQ(j.at("failed_check"), "periodic");
  EXPECT_TRUE(j.at("ode").at("period").is_null());
  EXPECT_EQ(j.at("checks").size(), 8u);
  EXPECT_TRUE(j.at("exact").contains("max_multiplier"));
  std::filesystem::remove_all(dir);
}

// slope0.05-push's two models agree to 2e-5 in max |λ| and 6e-4 in the fixed point: certified at
// the default tolerances (tests/evolve/certify_test.cpp), not when the user asks for closer.
TEST(CmdCertify, ModelsFartherApartThanTheUsersTolerancesAreNotCertified) {
  const auto r = pdw_test::pdw("certify " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --steps 40 --multiplier-tolerance 1e-6 --fixed-point-tolerance 1e-4", 600);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("pass  exact_period"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FAIL  exact_multipliers"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(tolerance 1e-06)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FAIL  exact_fixed_point"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(tolerance 0.0001)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not certified: exact_multipliers"), std::string::npos) << r.output;
}

// A mechanism file (the exact model only): the checks that apply pass, those that do not say so.
TEST(CmdCertify, AMechanismFileIsCertifiedSayingWhichChecksDoNotApply) {
  const auto r = pdw_test::pdw("certify " + pdw_test::shipped_walkers_dir + "compass-gait.json", 60);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("pass  jacobian"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pass  tolerances: at tolerances 1e-14, max step 0.025"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("n/a   exact_period"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("n/a   dt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("compass-gait.json: certified: period 1"), std::string::npos) << r.output;
}

TEST(CmdCertify, BadInputExitsTwoNamingIt) {
  auto r = pdw_test::pdw("certify /nonexistent/walker.json", 60);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/walker.json"), std::string::npos) << r.output;
  r = pdw_test::pdw("certify " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --steps 3", 60);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--steps"), std::string::npos) << r.output;
  r = pdw_test::pdw("certify " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --multiplier-tolerance 0", 60);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--multiplier-tolerance = 0: expected a number in [1e-09, 10]"), std::string::npos) << r.output;
  r = pdw_test::pdw("certify", 60);
  EXPECT_NE(r.code, 0) << r.output;
}

}  // namespace
