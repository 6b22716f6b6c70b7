// report.md's verdict and table as `pdw run` writes them: "none" where there is no period.
#include "io/run_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "drifting_walk.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

RunResults not_periodic() {
  RunResults r;
  r.gait = analysis::analyse_gait(test::drifting_walk(20), nullptr, {});
  r.walk.steps = 20;
  return r;
}

TEST(RunReport, NoPeriodReadsNone) {
  const RunResults r = not_periodic();
  const RunSummary s = summarise_run(r);
  EXPECT_FALSE(s.period);
  EXPECT_FALSE(s.transient_steps);
  EXPECT_EQ(s.verdict_line(), "walks 20 steps (walking), not periodic, max |λ| unknown");
  const std::string md = report_markdown(r, "/nonexistent");
  EXPECT_NE(md.find("| period (steps) | none |"), std::string::npos) << md;
  EXPECT_NE(md.find("| transient (steps) | none |"), std::string::npos) << md;
}

TEST(RunReport, TheHeadlineSaysWhetherTheWalkerIsCertifiedAndWhichCheckFailed) {
  RunResults r = not_periodic();
  r.certificate = evolve::Certificate{};
  r.certificate->checks = {{"periodic", false, "not periodic"}, {"orbit", false, "not run"}};
  EXPECT_EQ(summarise_run(r).verdict_line(), "walks 20 steps (walking), not periodic, not certified (periodic), max |λ| unknown");
  RunSummary s;
  s.steps = 300;
  s.outcome = "walking";
  s.period = 2;
  s.transient_steps = 18;
  s.max_multiplier = 0.2123;
  s.stable = true;
  s.certified = true;
  EXPECT_EQ(s.verdict_line(), "walks 300 steps (walking), periodic (period 2), transient 18 steps, stable, certified, max |λ| 0.212");
  const std::string md = report_markdown(r, "/nonexistent");
  EXPECT_NE(md.find("| certified | not certified: periodic: not periodic |"), std::string::npos) << md;
}

// The report links every figure by a URL that reaches its file: a name holding '#', '?', '%' or a
// space is percent-encoded (it was linked as typed, '#' starting a fragment), and HTML-escaped.
TEST(RunReport, FigureLinksArePercentEncoded) {
  const pdw_test::TestFolder dir;
  std::filesystem::create_directories(dir / "figures");
  for (const char* name : {"hip_height.svg", "a#b c%&.svg"}) std::ofstream(dir / "figures" / name) << "<svg/>";
  const std::string html = report_html(not_periodic(), dir.path());
  EXPECT_NE(html.find("<img src=\"figures/hip_height.svg\""), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"figures/a%23b%20c%25%26.svg\">"), std::string::npos) << html;
}

}  // namespace
}  // namespace pdw::io
