// The certificate on shipped walkers: a period-1 walker whose ODE and exact gaits agree is
// certified, every check passing with its numbers; a walker whose ODE walk does not settle is not,
// and says which check failed; settings out of range are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "evolve/certify.hpp"
#include "evolve/walker_analysis.hpp"
#include "io/walker_file.hpp"
#include "shared/shipped_walker.hpp"

namespace pdw::evolve {
namespace {

const CertificateCheck& check(const Certificate& c, const std::string& name) {
  for (const auto& k : c.checks)
    if (k.name == name) return k;
  throw std::logic_error("no check " + name);
}

TEST(Certify, APeriodOneWalkerWhoseModelsAgreeIsCertified) {
  const Certificate c = certify_walker(pdw_test::load_shipped_walker("slope0.05-push.json"));
  EXPECT_TRUE(c.certified) << c.verdict_line();
  EXPECT_EQ(c.first_failure(), nullptr);
  ASSERT_EQ(c.checks.size(), 8u);
  for (const auto& k : c.checks) EXPECT_TRUE(k.passed) << k.name << ": " << k.detail;
  EXPECT_EQ(c.period, 1);
  EXPECT_EQ(c.exact_period, 1);
  EXPECT_EQ(c.dt_period, 1);
  EXPECT_EQ(c.fd_step_period, 1);
  EXPECT_LT(c.max_multiplier, 1.0);
  EXPECT_LE(std::fabs(c.max_multiplier - c.exact_max_multiplier), c.settings.multiplier_tolerance);
  EXPECT_LE(c.fixed_point_distance, c.settings.fixed_point_tolerance);
  EXPECT_EQ(c.verdict_line().rfind("certified: period 1, stable", 0), 0u) << c.verdict_line();
  // The verdict its provenance records (scripts/certify-walkers) is this one.
  const auto recorded = io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.05-push.json").provenance;
  EXPECT_EQ(recorded.at("certificate").at("verdict").get<std::string>(), c.verdict_line());
}

TEST(Certify, EveryShippedGeneWalkerRecordsItsVerdict) {
  int recorded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(PDW_SOURCE_ROOT) + "/assets/walkers")) {
    if (entry.path().extension() != ".json") continue;  // the counterexamples' README
    const nlohmann::json doc = nlohmann::json::parse(std::ifstream(entry.path()));
    if (!doc.contains("genes")) continue;  // a mechanism, a rimless wheel: no gene walker to certify
    ASSERT_TRUE(doc.at("provenance").contains("certificate")) << entry.path() << ": run scripts/certify-walkers";
    const auto& c = doc["provenance"]["certificate"];
    EXPECT_TRUE(c.at("certified").is_boolean()) << entry.path();
    // A walker kept without a certificate says which check it fails.
    EXPECT_EQ(c.at("failed_check").is_string(), !c.at("certified").get<bool>()) << entry.path();
    ++recorded;
  }
  EXPECT_GE(recorded, 12);
}

TEST(Certify, AWalkThatDoesNotSettleIsNotCertifiedAndSaysWhy) {
  // slope0.1-rest converges slowly (max |λ| 0.84, docs/certify.md): after 40 steps its walk is
  // still ~1e-3 off its orbit, so it has no period within the tolerance and no orbit is sought.
  CertifySettings s;
  s.steps = 40;
  const Certificate c = certify_walker(pdw_test::load_shipped_walker("slope0.1-rest.json"), s);
  EXPECT_FALSE(c.certified);
  ASSERT_NE(c.first_failure(), nullptr);
  EXPECT_EQ(c.first_failure()->name, "periodic");
  EXPECT_EQ(c.period, 0);
  EXPECT_FALSE(check(c, "orbit").passed);
  EXPECT_FALSE(check(c, "stable").passed);
  EXPECT_FALSE(check(c, "exact_period").passed);
  EXPECT_NE(c.verdict_line().find("not certified: periodic: ODE free walk of 40 steps: not periodic"), std::string::npos)
      << c.verdict_line();
}

TEST(Certify, MultipliersThatMoveWithTheDifferenceStepAreNotStable) {
  // slope0.1-push at difference step 0.01: max |λ| 0.97, against 0.49 at 0.0025 and at the
  // default (docs/analysis.md): the nominal analysis handed in has unreliable multipliers.
  CertifySettings s;
  s.steps = 40;  // its transient is 17 steps
  const Walker w = pdw_test::load_shipped_walker("slope0.1-push.json");
  analysis::AnalysisSettings coarse = walker_analysis_settings();
  coarse.finite_difference_step = 0.01;
  const analysis::GaitAnalysis nominal = analyse_walker(w, s.sim, s.steps, coarse);
  ASSERT_EQ(nominal.period, 1);
  const Certificate c = certify_walker(w, s, &nominal);
  EXPECT_FALSE(c.multipliers_reliable);
  EXPECT_FALSE(c.certified);
  EXPECT_FALSE(check(c, "stable").passed);
  EXPECT_NE(check(c, "stable").detail.find("multipliers unreliable: max |lambda| 0.974 at difference step 0.01, 0.488 at 0.0025"),
            std::string::npos)
      << check(c, "stable").detail;
  EXPECT_EQ(c.first_failure()->name, "stable");
}

TEST(Certify, SettingsOutOfRangeAreRefusedByName) {
  CertifySettings s;
  s.multiplier_tolerance = 0;
  EXPECT_THROW(
      {
        try {
          certify_walker(pdw_test::load_shipped_walker("slope0.05-push.json"), s);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("multiplier_tolerance = 0"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  s = {};
  s.dt_factor = 1;
  EXPECT_THROW(certify_walker(pdw_test::load_shipped_walker("slope0.05-push.json"), s), std::invalid_argument);
  s = {};
  s.steps = 0;
  EXPECT_THROW(certify_walker(pdw_test::load_shipped_walker("slope0.05-push.json"), s), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::evolve
