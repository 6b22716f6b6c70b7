// commands::certify: the certificate of a walker file, and certificate.json as returned.
#include "commands/certify.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "commands/failure.hpp"
#include "commands_test_support.hpp"
#include "io/walker_file.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::CertifyRequest;
using pdw::commands::certify;

// What a model with an exact Jacobian and one implementation is certified by, and what does not apply.
const std::vector<std::string> one_model_checks{"periodic", "orbit", "stable", "jacobian", "tolerances"};
const std::vector<std::string> one_model_not_applicable{"exact_period", "exact_multipliers", "exact_fixed_point", "dt", "fd_step"};

std::vector<std::string> names_of(const std::vector<pdw::evolve::CertificateCheck>& checks) {
  std::vector<std::string> names;
  for (const auto& k : checks) names.push_back(k.name);
  return names;
}

TEST(CertifyCommand, TheCertificateIsWrittenAsReturned) {
  const pdw_test::TestFolder dir("pdw-commands-certify");
  CertifyRequest r;
  r.walker.file = pdw_test::walkers + "slope0.1-rest.json";  // does not settle in 40 steps
  r.settings.steps = 40;
  r.out = dir.path();
  const auto c = certify(r);
  EXPECT_FALSE(c.certificate.certified);
  ASSERT_FALSE(c.certificate.checks.empty());
  EXPECT_EQ(c.certificate.checks.front().name, "periodic");
  EXPECT_FALSE(c.certificate.checks.front().passed);
  ASSERT_EQ(c.written, std::vector<std::filesystem::path>{dir / "certificate.json"});
  const auto j = nlohmann::json::parse(pdw_test::file_text(dir / "certificate.json"));
  EXPECT_EQ(j.at("certified"), false);
  EXPECT_EQ(j.at("failed_check"), "periodic");
  EXPECT_EQ(j.at("checks").size(), c.certificate.checks.size());
}

// The certificate of a walker with one model (shipped file `name`), written into `dir`, with what
// every such certificate shows: certified by the one-model checks, the others listed, period 1.
pdw::evolve::Certificate one_model_certificate(const std::string& name, const pdw_test::TestFolder& dir) {
  CertifyRequest r;
  r.walker.file = pdw_test::walkers + name;
  r.out = dir.path();
  const auto c = certify(r).certificate;
  EXPECT_TRUE(c.certified) << c.verdict_line();
  EXPECT_TRUE(c.exact_only);
  EXPECT_EQ(names_of(c.checks), one_model_checks);
  EXPECT_EQ(names_of(c.not_applicable), one_model_not_applicable);
  EXPECT_EQ(c.exact_period, 1);
  return c;
}

// A mechanism file has one implementation, the exact model: it is certified by the checks that
// apply to one model, and the certificate lists those that do not.
TEST(CertifyCommand, AMechanismFileIsCertifiedByTheExactModelAlone) {
  const pdw_test::TestFolder dir("pdw-commands-certify-mechanism");
  const auto c = one_model_certificate("hsu-chen-kneed.json", dir);
  EXPECT_NEAR(c.exact_max_multiplier, 0.741, 1e-3);  // docs/kneed.md
  EXPECT_LT(c.jacobian_difference, c.settings.jacobian_tolerance);
  EXPECT_EQ(c.tight_period, 1);
  EXPECT_LT(c.tight_fixed_point_distance, 1e-10);
  const auto j = nlohmann::json::parse(pdw_test::file_text(dir / "certificate.json"));
  EXPECT_EQ(j.at("models"), nlohmann::json::array({"exact"}));
  EXPECT_EQ(j.at("not_applicable").size(), 5u);
  EXPECT_EQ(j.at("not_applicable")[3].at("name"), "dt");
  EXPECT_FALSE(j.contains("ode"));
  EXPECT_EQ(j.at("exact").at("period"), 1);
}

// The Jacobian check can fail: asked for more agreement than central differences can give (their
// O(h²) truncation is ~1e-7 here), the compass gait is not certified, and says why.
TEST(CertifyCommand, TheJacobianCheckFailsBelowWhatDifferencesCanResolve) {
  CertifyRequest r;
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  EXPECT_TRUE(certify(r).certificate.certified);
  r.settings.jacobian_tolerance = 1e-12;
  const auto c = certify(r).certificate;
  EXPECT_FALSE(c.certified);
  ASSERT_NE(c.first_failure(), nullptr);
  EXPECT_EQ(c.first_failure()->name, "jacobian");
  EXPECT_NE(c.verdict_line().find("max |J_fd - J|"), std::string::npos) << c.verdict_line();
}

// The rimless wheel has one model: it is certified by the checks that apply, its multiplier the
// closed form cos² 2α = 0.5 (α = π/8), its Jacobian exact (d ω_next / d ω through the saltation
// term), and the check can fail when asked for more than central differences resolve.
TEST(CertifyCommand, TheRimlessWheelIsCertifiedWithItsClosedFormMultiplier) {
  const pdw_test::TestFolder dir("pdw-commands-certify-rimless");
  const auto c = one_model_certificate("rimless-wheel.json", dir);
  EXPECT_NEAR(c.exact_max_multiplier, 0.5, 1e-9);
  EXPECT_NEAR(c.jacobian_norm, 0.5, 1e-9);
  EXPECT_EQ(c.tight_period, 1);
  EXPECT_LT(c.tight_fixed_point_distance, 1e-12);
  EXPECT_NE(c.checks.back().detail.find("at tolerances 1e-15, max step 0.005"), std::string::npos) << c.checks.back().detail;
  EXPECT_NE(c.verdict_line().find("rimless_wheel model; the only one"), std::string::npos) << c.verdict_line();
  const auto j = nlohmann::json::parse(pdw_test::file_text(dir / "certificate.json"));
  EXPECT_EQ(j.at("models"), nlohmann::json::array({"rimless_wheel"}));
  EXPECT_NEAR(j.at("exact").at("max_multiplier").get<double>(), 0.5, 1e-9);

  CertifyRequest r;
  r.walker.file = pdw_test::walkers + "rimless-wheel.json";
  r.settings.jacobian_tolerance = 1e-13;  // central differences agree to ~6e-11 here
  const auto strict = certify(r).certificate;
  ASSERT_NE(strict.first_failure(), nullptr);
  EXPECT_EQ(strict.first_failure()->name, "jacobian");
}

// The simplest walker has no exact Jacobian: its multipliers come from central differences, so
// its certificate checks the verdict at ten times the difference step instead, and says the
// Jacobian check does not apply.
TEST(CertifyCommand, TheSimplestWalkerIsCertifiedAtAnotherDifferenceStep) {
  const pdw_test::TestFolder dir("pdw-commands-certify-simplest");
  std::ofstream(dir / "simplest.json") << R"({"model": "simplest", "slope": 0.009})";
  CertifyRequest r;
  r.walker.file = (dir / "simplest.json").string();
  r.out = dir.path();
  const auto c = certify(r).certificate;
  EXPECT_TRUE(c.certified) << c.verdict_line();
  EXPECT_EQ(names_of(c.checks), (std::vector<std::string>{"periodic", "orbit", "stable", "fd_step", "tolerances"}));
  EXPECT_EQ(names_of(c.not_applicable), (std::vector<std::string>{"exact_period", "exact_multipliers", "exact_fixed_point", "dt", "jacobian"}));
  EXPECT_EQ(c.exact_period, 1);
  EXPECT_EQ(c.fd_step_period, 1);
  EXPECT_NEAR(c.fd_step_max_multiplier, c.exact_max_multiplier, 1e-4);
  const auto j = nlohmann::json::parse(pdw_test::file_text(dir / "certificate.json"));
  EXPECT_EQ(j.at("models"), nlohmann::json::array({"simplest"}));
  EXPECT_EQ(j.at("fd_step").at("period"), 1);
}

}  // namespace
