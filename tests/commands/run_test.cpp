// commands::run: the stages in order on a tiny config, the results as the files say, and every
// setting checked before the first stage.
#include "commands/run.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "commands_test_support.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::RunRequest;

RunRequest tiny(const std::filesystem::path& out) {
  RunRequest r;
  r.config = pdw_test::tiny_toml;
  r.out = out;
  r.steps = 6;
  r.analyse_steps = 8;
  r.no_video = true;
  return r;
}

TEST(RunCommand, TheStagesRunInOrderAndTheResultsAreTheFiles) {
  const pdw_test::TestFolder dir("pdw-commands-run");
  std::vector<int> stages;
  std::vector<std::string> notes;
  pdw::commands::RunProgress progress;
  progress.stage = [&](int n, const std::string&) { stages.push_back(n); };
  progress.note = [&](const std::string& line) { notes.push_back(line); };
  const auto r = pdw::commands::run(tiny(dir / "out"), progress);
  EXPECT_EQ(stages, (std::vector<int>{1, 2, 3, 5, 6}));  // no video: no stage 4
  EXPECT_EQ(r.dir, dir / "out");
  EXPECT_EQ(r.config, pdw_test::tiny_toml);
  ASSERT_GE(notes.size(), 2u);
  EXPECT_EQ(notes[0].rfind("wrote " + (dir / "out" / "gait.json").string(), 0), 0u) << notes[0];
  const auto summary = nlohmann::json::parse(pdw_test::file_text(dir / "out" / "summary.json"));
  EXPECT_EQ(summary.at("steps"), r.results.walk.steps);
  const auto gait = nlohmann::json::parse(pdw_test::file_text(dir / "out" / "gait.json"));
  EXPECT_EQ(gait.at("period").is_null(), r.results.gait.period == 0);
  ASSERT_TRUE(r.results.certificate);
  EXPECT_NE(notes[0].find(r.results.certificate->verdict_line()), std::string::npos) << notes[0];
  for (const char* f : {"best.json", "evolution.csv", "certificate.json", "report.md", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "gait.mp4"));
  EXPECT_FALSE(r.verdict_line.empty());
  EXPECT_NE(pdw_test::file_text(dir / "out" / "report.md").find(std::to_string(r.results.walk.steps)), std::string::npos);
}

TEST(RunCommand, ABadSizeIsRefusedBeforeTheFirstStage) {
  const pdw_test::TestFolder dir("pdw-commands-run-bad");
  RunRequest r = tiny(dir / "out");
  r.size = "320";
  r.no_video = false;
  int stages = 0;
  pdw::commands::RunProgress progress;
  progress.stage = [&](int, const std::string&) { ++stages; };
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { pdw::commands::run(r, progress); }, "size = 320: expected WIDTHxHEIGHT, e.g. 960x540"));
  EXPECT_EQ(stages, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "evolution.csv"));
}

TEST(RunCommand, WithoutAConfigItRunsTheShippedQuickToml) {
  EXPECT_EQ(pdw::commands::run_config_file("some.toml"), "some.toml");
  const std::string shipped = pdw::commands::run_config_file("");  // this build finds its source tree's assets
  EXPECT_EQ(std::filesystem::path(shipped).filename(), "quick.toml");
  EXPECT_TRUE(std::filesystem::exists(shipped)) << shipped;
}

// A run into a folder that an earlier analyse, plot and render wrote (issue 26, probe 4): their
// figures, video and sweep are removed before the run, the report shows only what the run made,
// and manifest.json lists exactly that, every file of it in the folder.
TEST(RunCommand, WhatEarlierCommandsLeftIsRemovedAndTheReportShowsOnlyWhatTheRunMade) {
  const pdw_test::TestFolder dir("pdw-commands-run-stale");
  const auto out = dir / "out";
  std::filesystem::create_directories(out / "figures");
  for (const char* f : {"figures/earlier_walker.svg", "figures/earlier_walker.png", "gait.mp4", "filmstrip.png", "sweep.json"})
    std::ofstream(out / f) << "from an earlier command";
  std::ofstream(out / "notes.txt") << "the user's";
  std::vector<std::string> notes;
  pdw::commands::RunProgress progress;
  progress.note = [&](const std::string& line) { notes.push_back(line); };
  const auto r = pdw::commands::run(tiny(out), progress);
  ASSERT_FALSE(notes.empty());
  EXPECT_EQ(notes[0].rfind("removed 5 files an earlier command left in " + out.string(), 0), 0u) << notes[0];
  for (const char* f : {"figures/earlier_walker.svg", "figures/earlier_walker.png", "gait.mp4", "filmstrip.png", "sweep.json"})
    EXPECT_FALSE(std::filesystem::exists(out / f)) << f;
  EXPECT_TRUE(std::filesystem::exists(out / "notes.txt"));
  const std::string html = pdw_test::file_text(out / "report.html");
  EXPECT_EQ(html.find("earlier_walker"), std::string::npos) << html;
  EXPECT_EQ(html.find("gait.mp4"), std::string::npos) << html;
  const auto manifest = nlohmann::json::parse(pdw_test::file_text(out / "manifest.json")).at("files").get<std::vector<std::string>>();
  EXPECT_EQ(manifest, r.results.made);
  for (const auto& f : manifest) EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  for (const auto& e : std::filesystem::directory_iterator(out / "figures"))  // every figure there is the run's
    EXPECT_NE(std::find(manifest.begin(), manifest.end(), "figures/" + e.path().filename().string()), manifest.end()) << e.path();
}

}  // namespace
