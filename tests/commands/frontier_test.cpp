// commands::frontier: every start checkpointed, a resumed search gives the same files byte for
// byte as one that ran through, and what cannot be searched is refused naming the input.
#include "commands/frontier.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "commands/failure.hpp"
#include "commands_test_support.hpp"
#include "shared/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using pdw::commands::FrontierRequest;

// 3 starts of 11 evaluations on a short ladder, seeded at the from-rest record walker.
FrontierRequest small(const fs::path& out) {
  FrontierRequest r;
  r.out = out;
  r.settings.starts = 3;
  r.settings.population = 5;
  r.settings.generations = 1;
  r.settings.threads = 2;
  r.settings.objective.gait.walk_steps = 40;
  r.settings.objective.slope_min = 0.11;
  r.settings.objective.slope_max = 0.13;
  r.settings.objective.bisections = 2;
  r.start_from = {{pdw_test::walkers + "evolved-stability-rest-slope0.12.json", false}};
  r.best = 2;
  r.plot = false;
  return r;
}

std::string text(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string failure_of(const FrontierRequest& r) {
  try {
    pdw::commands::frontier(r);
  } catch (const pdw::commands::Failure& e) {
    EXPECT_EQ(e.kind, pdw::commands::Failure::Kind::bad_request);
    return e.what();
  }
  return "no failure";
}

TEST(FrontierCommand, AResumedSearchWritesWhatAnUninterruptedOneDoes) {
  const pdw_test::TestFolder through("pdw-frontier-through"), resumed("pdw-frontier-resumed");
  const auto whole = pdw::commands::frontier(small(through.path()));
  ASSERT_EQ(whole.starts.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(pdw::commands::start_file(through.path(), i)));
  EXPECT_TRUE(fs::exists(through.path() / "walkers" / "best.json"));

  // The same search with 2 starts, start 1's checkpoint lost, resumed with all 3: starts 1 and 2 run.
  FrontierRequest part = small(resumed.path());
  part.settings.starts = 2;
  pdw::commands::frontier(part);
  fs::remove(pdw::commands::start_file(resumed.path(), 1));
  FrontierRequest again = small(resumed.path());
  again.resume = true;
  std::vector<std::string> notes;
  const auto r = pdw::commands::frontier(again, [&](const std::string& line) { notes.push_back(line); });
  EXPECT_EQ(r.resumed, 1);
  ASSERT_EQ(notes.size(), 3u);  // "resuming: ...", then starts 1 and 2's progress lines
  EXPECT_EQ(notes[0], "resuming: 1 of 3 starts already done");
  EXPECT_NE(notes[1].find(" done (2 of 3, "), std::string::npos) << notes[1];
  for (const char* f : {"starts.csv", "convergence.csv", "frontier.csv", "starts/start-0001.json", "starts/start-0002.json",
                        "walkers/best.json"})
    EXPECT_EQ(text(resumed.path() / f), text(through.path() / f)) << f;
}

TEST(FrontierCommand, AFolderWithASearchNeedsResumeAndTheSameSettings) {
  const pdw_test::TestFolder dir("pdw-frontier-folder");
  FrontierRequest one = small(dir.path());
  one.settings.starts = 1;
  pdw::commands::frontier(one);
  EXPECT_EQ(failure_of(small(dir.path())), "pdw frontier: out " + dir.path().string() +
                                               " already holds a frontier search: pass resume to continue it, or choose "
                                               "another folder");
  FrontierRequest other = small(dir.path());
  other.resume = true;
  other.settings.seed = 2;
  EXPECT_EQ(failure_of(other), "pdw frontier: resume: " + (dir.path() / "settings.json").string() +
                                   " was a search with seed = 1, this one has 2: resume with the same settings, or choose "
                                   "another folder");
}

TEST(FrontierCommand, BadInputIsRefusedNamingIt) {
  const pdw_test::TestFolder dir("pdw-frontier-bad");
  FrontierRequest r = small(dir.path());
  r.settings.population = 4;
  EXPECT_EQ(failure_of(r), "pdw frontier: frontier search: population = 4, expected 5..1000 (pagmo's CMA-ES needs at least 5)");
  r = small(dir.path());
  r.start_from = {{pdw_test::walkers + "compass-gait.json", false}};
  EXPECT_NE(failure_of(r).find("pdw frontier: start_from " + pdw_test::walkers + "compass-gait.json: "), std::string::npos);
  r = small("");
  EXPECT_EQ(failure_of(r), "pdw frontier: out is required (the search checkpoints every start there)");
  EXPECT_FALSE(fs::exists(dir.path() / "settings.json"));  // nothing is written for a refused request
}

}  // namespace
