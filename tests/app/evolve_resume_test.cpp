// pdw evolve: an interrupted run resumed from its checkpoint writes the files an uninterrupted run
// writes, byte for byte, whatever the thread count; its wall times go to timing.csv, appended to.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "app_test_support.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using pdw_test::read;

int evolve(const fs::path& out, const std::string& extra) {
  const std::string cmd = std::string(PDW_BINARY) + " evolve --config " + PDW_SOURCE_ROOT + "/tests/app/tiny.toml --out " +
                          out.string() + " " + extra + " > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

TEST(PdwEvolve, ResumeAndThreadCountGiveTheSameFiles) {
  const fs::path base = fs::temp_directory_path() / "pdw_evolve_resume";
  fs::remove_all(base);
  ASSERT_EQ(evolve(base / "straight", "--generations 3 --threads 1"), 0);
  ASSERT_EQ(evolve(base / "resumed", "--generations 1 --threads 2"), 0);
  ASSERT_EQ(evolve(base / "resumed", "--generations 3 --threads 2 --resume"), 0);
  for (const char* f : {"evolution.csv", "best.json", "population.json", "checkpoint.json"})
    EXPECT_EQ(read(base / "straight" / f), read(base / "resumed" / f)) << f;
  EXPECT_NE(read(base / "straight" / "evolution.csv").find("\n3,"), std::string::npos);
  // timing.csv: one header, then generations 0..3 once each, the resumed run appending to its file.
  for (const char* run : {"straight", "resumed"}) {
    std::istringstream timing(read(base / run / "timing.csv"));
    std::string line;
    std::getline(timing, line);
    EXPECT_EQ(line, "generation,wall_seconds") << run;
    for (int g = 0; g <= 3; ++g) {
      ASSERT_TRUE(std::getline(timing, line)) << run;
      EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(g)) << run;
    }
    EXPECT_FALSE(std::getline(timing, line)) << run << ": " << line;
  }
  fs::remove_all(base);
}

TEST(PdwEvolve, ABadConfigNamesTheKey) {
  const fs::path bad = fs::temp_directory_path() / "pdw_bad_config.toml";
  std::ofstream(bad) << "[ga]\npopulation = -3\n";
  const auto r = pdw_test::pdw("evolve --config " + bad.string() + " --out /tmp/pdw_bad_out");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("ga.population"), std::string::npos) << r.output;
}

}  // namespace
