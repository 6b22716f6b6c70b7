// The library names a request's fields (core/field_error.hpp); pdw names each by its flag
// (src/app/field_flags.hpp): its own ("--start-slope" for start_slope), one named otherwise
// (render's --out sets mp4, plot's --format formats, sweep's --steps kept), or a config key's.
// Each row once read so in the library's own message and must still read so on the command line.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "shared/walker_folder.hpp"

namespace {

namespace fs = std::filesystem;
using pdw_test::CommandRun;

void expect_message(const std::string& args, const std::string& message, int code = 2) {
  const CommandRun r = pdw_test::pdw(args, 60);
  EXPECT_EQ(r.code, code) << "pdw " << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "pdw " << args << "\n" << r.output;
}

bool has_render() { return pdw_test::pdw("render --help").code == 0; }

TEST(FieldFlags, FlagsNamedOtherwiseThanTheirFields) {
  const pdw_test::TestFolder out;
  if (has_render()) {
    expect_message("render " + pdw_test::shipped_walkers_dir + "slope0.05-push.json",
                   "pdw: nothing to write: give --out FILE.mp4, --frames DIR and/or --filmstrip FILE.png");
    std::ofstream(out / "file") << "not a folder";
    expect_message("render " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --frames " + (out / "file" / "frames").string(),
                   "pdw: --frames: folder " + (out / "file" / "frames").string() + " does not exist");
  }
  expect_message("plot " + out.path().string() + " --format gif", "pdw: --format: 'gif' is not a figure format (expected png, svg or png,svg)");
  expect_message("sweep --model simplest --slopes 0.01:0.02:0.001 --steps 4", "pdw: pdw sweep: --steps 4: too few to tell a period");
}

TEST(FieldFlags, FieldsOfTheLibrariesBelowTheCommands) {
  const pdw_test::TestFolder dir;
  // A walker file's gene out of range: the walker reader's message names the flag that allows it.
  nlohmann::json w = nlohmann::json::parse(std::ifstream(pdw_test::shipped_walkers_dir + "slope0.05-push.json"));
  w["genes"]["sphere_radius"] = 5.0;
  std::ofstream(dir / "wide.json") << w.dump();
  expect_message("simulate " + (dir / "wide.json").string() + " --steps 1", "(pass --allow-out-of-range to explore outside the paper's ranges)");
  // The analysis library's section event, and its data table's columns.
  std::ofstream(dir / "walk.csv") << "time,x,y\n0,1,0\n1,1,1\n2,1,0\n3,1,1\n";
  expect_message("analyse --trajectory " + (dir / "walk.csv").string() + " --event x", "pdw: error: --event 'x': too few words");
  expect_message("analyse --data " + (dir / "walk.csv").string(), "a constant coordinate carries no dynamics (leave it out, e.g. with --columns)");
  expect_message("analyse --data " + (dir / "walk.csv").string() + " --event 'x switches'", "pdw: pdw analyse: --event needs --trajectory FILE");
  expect_message("simulate " + pdw_test::shipped_walkers_dir + "slope0.05-push.json --steps 0 --seconds 0", "pdw simulate: give --steps or --seconds a positive value");
}

}  // namespace
