// commands::certify: the certificate of a walker file, and certificate.json as returned.
#include "commands/certify.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "commands_test_support.hpp"
#include "io/walker_file.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::CertifyRequest;
using pdw::commands::certify;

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

TEST(CertifyCommand, AMechanismFileHasNoGenesToCertify) {
  CertifyRequest r;
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  EXPECT_THROW(certify(r), pdw::io::WalkerFileError);
}

}  // namespace
