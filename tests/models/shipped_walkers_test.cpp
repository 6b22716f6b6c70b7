// The shipped walkers do what their folder says, each by its own model at its default settings
// (models/registry.hpp): every file in assets/walkers walks 300 steps from its own start; every
// file in assets/walkers/counterexamples does what its line in that folder's README.md says
// ("falls after N steps").  The files are listed when the test runs, so a walker added to either
// folder is checked without touching this file, and a file no model opens fails here by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "models/registry.hpp"

namespace pdw {
namespace {

namespace fs = std::filesystem;

const fs::path walkers_folder = fs::path(PDW_SOURCE_ROOT) / "assets" / "walkers";
const fs::path counterexamples_folder = walkers_folder / "counterexamples";
constexpr int walking_steps = 300;

std::vector<fs::path> walker_files(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The walk of `file` by its own model: `max_steps` impacts, or (0) until it stops within 60 time
// units.  nullopt, with the test failed naming the file, when no model opens it.
std::optional<models::Trajectory> walk(const fs::path& file, int max_steps) {
  try {
    const auto model = models::open_walker_file(file.string());
    return model->simulate({.max_steps = max_steps, .max_time = max_steps > 0 ? 0.0 : 60.0});
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << " cannot be simulated by its own model: " << e.what();
    return std::nullopt;
  }
}

TEST(ShippedWalkers, EachWalks300StepsByItsOwnModel) {
  const auto files = walker_files(walkers_folder);
  EXPECT_GE(files.size(), 13u);
  for (const auto& f : files) {
    const auto t = walk(f, walking_steps);
    if (!t) continue;
    EXPECT_EQ(t->steps, walking_steps) << f << ": " << t->reason
                                       << "; a walker that does not walk belongs in assets/walkers/counterexamples";
    EXPECT_EQ(t->outcome, "walking") << f << ": " << t->reason;
  }
}

// The README's claim for each file: "- `FILE.json`: falls after N steps ...".  A line naming a
// file in another form is one this test cannot check: listed in `unreadable`.
std::map<std::string, int> readme_claims(std::vector<std::string>* unreadable) {
  std::map<std::string, int> claims;
  std::ifstream readme(counterexamples_folder / "README.md");
  const std::regex names_a_file(R"(^- `([^`]+\.json)`)");
  const std::regex falls(R"(^- `([^`]+\.json)`: falls after (\d+) steps?\b)");
  std::string line;
  std::smatch m;
  while (std::getline(readme, line)) {
    if (std::regex_search(line, m, falls)) {
      EXPECT_TRUE(claims.emplace(m[1], std::stoi(m[2])).second) << m[1] << " has two lines in the README";
    } else if (std::regex_search(line, m, names_a_file)) {
      unreadable->push_back(line);
    }
  }
  return claims;
}

TEST(ShippedWalkers, EachCounterexampleDoesWhatItsReadmeLineSays) {
  std::vector<std::string> unreadable;
  const std::map<std::string, int> claims = readme_claims(&unreadable);
  for (const auto& line : unreadable) ADD_FAILURE() << "a README line this test cannot check (expected \"falls after N steps\"): " << line;
  std::size_t checked = 0;
  for (const auto& f : walker_files(counterexamples_folder)) {
    const auto claim = claims.find(f.filename().string());
    if (claim == claims.end()) {
      ADD_FAILURE() << f << " has no line in assets/walkers/counterexamples/README.md";
      continue;
    }
    const auto t = walk(f, 0);
    if (!t) continue;
    EXPECT_EQ(t->steps, claim->second) << f << ": " << t->reason;
    EXPECT_EQ(t->outcome, "fell") << f << ": " << t->reason;
    ++checked;
  }
  for (const auto& [name, steps] : claims)
    EXPECT_TRUE(fs::exists(counterexamples_folder / name)) << "the README names " << name << ", which is not there";
  EXPECT_GE(checked, 2u);
}

}  // namespace
}  // namespace pdw
