// `pdw run` on a tiny config produces every output file the README lists, and its report's
// numbers are the ones in gait.json and summary.json.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "app_test_support.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using pdw_test::read;

TEST(PdwRun, TinyConfigWritesEveryOutputAndAConsistentReport) {
  const fs::path out = pdw_test::scratch("pdw_run_test");
  fs::remove_all(out);
  const std::string cmd = std::string(PDW_BINARY) + " run --config " + PDW_SOURCE_ROOT +
                          "/tests/app/tiny.toml --out " + out.string() +
                          " --steps 6 --analyse-steps 8 --video-seconds 2 --size 320x180 > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(out.string() + ".log");
  for (const char* f : {"best.json", "evolution.csv", "population.json", "config.json", "checkpoint.json", "gait.json",
                        "return_map.csv", "summary.json", "trajectory.csv", "events.csv", "gait.mp4",
                        "report.md", "report.html", "figures/evolution_fitness.png", "figures/hip_height.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto gait = nlohmann::json::parse(read(out / "gait.json"));
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  const std::string md = read(out / "report.md");
  EXPECT_EQ(fs::exists(out / "filmstrip.png"), summary["steps"].get<int>() >= 2);
  EXPECT_NE(md.find("| steps walked | " + std::to_string(summary["steps"].get<int>()) + " |"), std::string::npos) << md;
  const std::string period = gait["period"].is_null() ? "none" : std::to_string(gait["period"].get<int>());
  EXPECT_NE(md.find("| period (steps) | " + period + " |"), std::string::npos) << md;
  const std::string transient = gait["transient_steps"].is_null() ? "none" : std::to_string(gait["transient_steps"].get<int>());
  EXPECT_NE(md.find("| transient (steps) | " + transient + " |"), std::string::npos) << md;
  EXPECT_NE(md.find("| max \\|Floquet multiplier\\| | "), std::string::npos) << "a '|' inside a cell splits the row: " << md;
  // Both reports name only files the run made (tests/app/browser opens report.html in Chromium).
  const std::string html = read(out / "report.html");
  for (const char* f : {"gait.mp4", "filmstrip.png"}) {
    EXPECT_EQ(md.find(f) != std::string::npos, fs::exists(out / f)) << f << "\n" << md;
    EXPECT_EQ(html.find(f) != std::string::npos, fs::exists(out / f)) << f << "\n" << html;
  }
  fs::remove_all(out);
}

TEST(PdwRun, EveryFlagIsCheckedBeforeTheFirstStage) {
  const fs::path out = pdw_test::scratch("pdw_run_bad_flags");
  fs::remove_all(out);
  const std::string run = "run --config " + std::string(PDW_SOURCE_ROOT) + "/tests/app/tiny.toml --out " + out.string();
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--size 0x0", "--size 0x0: render setting width = 0: expected an even number of pixels in [16, 8192]"},
           {"--size 320", "--size = 320: expected WIDTHxHEIGHT"},
           {"--steps 0", "--steps = 0: expected a whole number in [1, 10000000] (steps)"},
           {"--analyse-steps 2.5", "--analyse-steps = 2.5: expected a whole number"},
           {"--video-seconds nan", "--video-seconds = nan: expected a number in [0.001, 600] (time units)"}}) {
    const auto r = pdw_test::pdw(run + " " + flags);
    EXPECT_EQ(r.code, 2) << flags << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << flags << "\n" << r.output;
    EXPECT_EQ(r.output.find("[1/6]"), std::string::npos) << flags << ": evolved before the flags were checked\n" << r.output;
    EXPECT_FALSE(fs::exists(out / "evolution.csv")) << flags;
  }
  fs::remove_all(out);
}

// Names the hostile probe of issue 26 gave: a stage named "walk\nfast" lost the figures and the
// report (the plots' CSV reader split its quoted line break), and a folder named run:1 failed as a
// libav URL.  Both now give every output; and --no-video lists no gait.mp4.
TEST(PdwRun, ALineBreakInAStageNameAndAColonInTheFolderStillGiveTheReport) {
  const fs::path dir = pdw_test::scratch("pdw_run_names");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string config = read(std::string(PDW_SOURCE_ROOT) + "/tests/app/tiny.toml");
  config.replace(config.find("name = \"walk\""), 13, "name = \"walk\\nfast\"");
  std::ofstream(dir / "names.toml") << config;
  const fs::path out = dir / "run:1";  // given as the relative run:1, which reads as a URL of protocol 'run'
  const std::string log = (dir / "run.log").string();
  const std::string cmd = "cd " + dir.string() + " && " + PDW_BINARY + " run --config names.toml --out run:1" +
                          " --steps 6 --analyse-steps 8 --video-seconds 1 --size 320x180 > " + log + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read(log);
  EXPECT_EQ(read(log).find("figure failed"), std::string::npos) << read(log);
  for (const char* f : {"report.html", "report.md", "gait.mp4", "figures/evolution_fitness.png", "figures/evolution_steps.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << read(log);
  EXPECT_NE(read(out / "evolution.csv").find("\"walk\nfast\""), std::string::npos);
  const auto plain = pdw_test::pdw("run --no-video --config " + (dir / "names.toml").string() + " --out " + (dir / "plain").string() +
                                   " --steps 6 --analyse-steps 8");
  EXPECT_EQ(plain.code, 0) << plain.output;
  EXPECT_NE(plain.output.find("pdw run: results in"), std::string::npos) << plain.output;
  EXPECT_EQ(plain.output.find("gait.mp4"), std::string::npos) << plain.output;
  fs::remove_all(dir);
}

}  // namespace
