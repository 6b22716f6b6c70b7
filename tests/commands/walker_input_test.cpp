// commands::read_walker, and every command that reads a walker file: a gene outside the paper's
// ranges is refused unless --allow-out-of-range, and then each command tells it (a note, or the
// sweep's warnings), whichever model it simulates.
#include "commands/walker_input.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "commands/analyse.hpp"
#include "commands/basin.hpp"
#include "commands/certify.hpp"
#include "commands/sweep.hpp"
#include "commands_test_support.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw::commands {
namespace {

const std::string too_big = "gene 'thigh_width' = 0.61 is outside its range [0.15, 0.6]";

// slope0.05-push with its thighs a little wider than the paper allows (the walk barely changes).
WalkerInput out_of_range(const pdw_test::TestFolder& dir) {
  nlohmann::json w = nlohmann::json::parse(pdw_test::file_text(pdw_test::walkers + "slope0.05-push.json"));
  w["genes"]["thigh_width"] = 0.61;
  const auto path = dir / "big-feet.json";
  std::ofstream(path) << w.dump(2);
  return {path.string(), true};
}

// The notes a call says.
struct Heard {
  std::vector<std::string> lines;
  Note note() {
    return [this](const std::string& line) { lines.push_back(line); };
  }
  bool warned() const {
    for (const auto& l : lines)
      if (l.rfind("warning: ", 0) == 0 && l.find(too_big) != std::string::npos) return true;
    return false;
  }
};

TEST(WalkerInput, AGeneOutsideItsRangeIsRefusedUnlessAllowedAndThenSaid) {
  const pdw_test::TestFolder dir("pdw-commands-walker-input");
  WalkerInput input = out_of_range(dir);
  Heard heard;
  const io::WalkerFile file = read_walker(input, heard.note());
  EXPECT_EQ(file.walker.genes.thigh_width, 0.61);
  EXPECT_EQ(heard.lines.size(), 1u);
  EXPECT_TRUE(heard.warned());
  Heard exact;
  read_kneed_walker(input, exact.note());
  EXPECT_TRUE(exact.warned());
  input.allow_out_of_range = false;
  try {
    read_walker(input, {});
    ADD_FAILURE() << "an out-of-range gene was accepted";
  } catch (const io::WalkerFileError& e) {
    EXPECT_NE(std::string(e.what()).find(too_big), std::string::npos) << e.what();
  }
}

TEST(WalkerInput, EveryCommandThatReadsAWalkerTellsItsWarnings) {
  const pdw_test::TestFolder dir("pdw-commands-walker-input");
  const WalkerInput input = out_of_range(dir);
  for (const char* model : {"ode", "kneed"}) {
    AnalyseRequest a;
    a.walker = input;
    a.model = model;
    a.steps = 3;
    Heard heard;
    analyse(a, heard.note());
    EXPECT_TRUE(heard.warned()) << "analyse --model " << model;
  }
  BasinRequest b;
  b.walker = input;
  b.theta = "0.2:0.2:0.1";
  b.push = "0.1:0.1:0.1";
  Heard basin_heard;
  basin(b, basin_heard.note());
  EXPECT_TRUE(basin_heard.warned()) << "basin";
  CertifyRequest c;
  c.walker = input;
  c.settings.steps = 16;
  Heard certify_heard;
  certify(c, certify_heard.note());
  EXPECT_TRUE(certify_heard.warned()) << "certify";
  for (const char* model : {"ode", "kneed"}) {
    SweepRequest s;
    s.walker = input;
    s.model = model;
    s.slopes = "0.05";
    s.walk_steps = 20;
    s.settings.brute_force = false;
    s.settings.follow_branches = false;
    s.overrides.transient = 10;
    s.overrides.kept = 9;
    const SweepOutcome o = sweep(s);
    bool warned = false;
    for (const auto& w : o.warnings) warned |= w.find(too_big) != std::string::npos;
    EXPECT_TRUE(warned) << "sweep --model " << model;
  }
}

}  // namespace
}  // namespace pdw::commands
