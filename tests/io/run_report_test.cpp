// report.md's verdict and table as `pdw run` writes them: "none" where there is no period.
#include "io/run_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "drifting_walk.hpp"
#include "io/run_outputs.hpp"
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
  const std::string md = report_markdown(r);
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
  const std::string md = report_markdown(r);
  EXPECT_NE(md.find("| certified | not certified: periodic: not periodic |"), std::string::npos) << md;
}

// The report links every figure by a URL that reaches its file: a name holding '#', '?', '%' or a
// space is percent-encoded (it was linked as typed, '#' starting a fragment), and HTML-escaped.
TEST(RunReport, FigureLinksArePercentEncoded) {
  RunResults r = not_periodic();
  r.made = {"figures/hip_height.svg", "figures/a#b c%&.svg"};
  const std::string html = report_html(r);
  EXPECT_NE(html.find("<img src=\"figures/hip_height.svg\""), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"figures/a%23b%20c%25%26.svg\">"), std::string::npos) << html;
}

// The report shows what the run made and nothing else its folder holds: a figure, a video or a
// filmstrip an earlier command left there (a walker that fell at step 0 has no figures of its
// own, a run with --no-video no video) is not shown as this run's (issue 26, probe 4).
TEST(RunReport, OnlyTheFilesTheRunMadeAreShown) {
  const pdw_test::TestFolder dir;
  std::filesystem::create_directories(dir / "figures");
  for (const char* name : {"figures/hip_height.svg", "figures/hip_height.png", "figures/step_period.svg", "gait.mp4", "filmstrip.png"})
    std::ofstream(dir / name) << "old";
  RunResults r = not_periodic();
  r.made = {"figures/step_period.svg"};
  const std::string html = report_html(r), md = report_markdown(r);
  EXPECT_NE(html.find("figures/step_period.svg"), std::string::npos) << html;
  for (const char* stale : {"hip_height", "gait.mp4", "filmstrip.png"}) {
    EXPECT_EQ(html.find(stale), std::string::npos) << stale << "\n" << html;
    EXPECT_EQ(md.find(stale), std::string::npos) << stale << "\n" << md;
  }
  r.made = {"gait.mp4", "filmstrip.png", "figures/hip_height.png"};
  EXPECT_NE(report_html(r).find("<video src=\"gait.mp4\""), std::string::npos);
  EXPECT_NE(report_markdown(r).find("![hip_height](figures/hip_height.png)"), std::string::npos) << report_markdown(r);
}

// What earlier commands left in a run's folder is removed before the run, and nothing else:
// the evolution's files and files pdw does not write stay.
TEST(RunOutputs, EarlierOutputsAreRemovedAndNothingElse) {
  const pdw_test::TestFolder dir;
  std::filesystem::create_directories(dir / "figures");
  const std::vector<std::string> earlier{"gait.json", "summary.json", "sweep.json", "gait.mp4", "report.html", "figures/a.svg", "figures/a.gp"};
  const std::vector<std::string> kept{"best.json", "evolution.csv", "checkpoint.json", "notes.txt", "figures/README"};
  for (const auto& f : earlier) std::ofstream(dir / f) << "old";
  for (const auto& f : kept) std::ofstream(dir / f) << "keep";
  const auto removed = remove_earlier_outputs(dir.path());
  EXPECT_EQ(std::set<std::string>(removed.begin(), removed.end()), std::set<std::string>(earlier.begin(), earlier.end()));
  for (const auto& f : earlier) EXPECT_FALSE(std::filesystem::exists(dir / f)) << f;
  for (const auto& f : kept) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  write_run_manifest(dir.path(), {"gait.json", "figures/b.svg"});
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "manifest.json")),
            (nlohmann::json{{"files", {"gait.json", "figures/b.svg"}}}));
}

}  // namespace
}  // namespace pdw::io
