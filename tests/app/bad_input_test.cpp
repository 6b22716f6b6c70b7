// Bad inputs that once got through, as a user meets them on the command line: each now exits
// non-zero at once with a message naming the flag, key or file, the value and what was expected.
// The library-level tests of the same rows: tests/sim (ode_error, sim_settings), tests/io
// (walker_file, input_file), tests/evolve (resume_check, walker_stride_map), tests/app/interrupt.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "shared/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using pdw_test::CommandRun;

const std::string walker = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/evolved-quick-slope0.1.json";
const std::string tiny = std::string(PDW_SOURCE_ROOT) + "/tests/app/tiny.toml";

// Each row once hung or ran without end: a minute is far more than any refusal takes.
CommandRun pdw(const std::string& args) { return pdw_test::pdw(args, 60); }

// tiny.toml with its text `from` replaced by `to`, written to `file`.
void write_tiny_with(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(tiny);
  std::stringstream text;
  text << in.rdbuf();
  std::string config = text.str();
  config.replace(config.find(from), from.size(), to);
  std::ofstream(file) << config;
}

void expect_refused(const std::string& args, const std::string& message, int code = 2) {
  const CommandRun r = pdw(args);
  EXPECT_EQ(r.code, code) << "pdw " << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "pdw " << args << "\n" << r.output;
}

TEST(BadInput, NonFiniteAndOutOfRangeSimulationFlags) {
  const std::string dt = ": expected a number in [1e-06, 0.1] (time units)";
  expect_refused("simulate " + walker + " --dt 1e-200", "--dt = 1e-200" + dt);  // was SIGABRT (exit 134)
  expect_refused("simulate " + walker + " --dt 1e-200 --plain-stepping", "--dt = 1e-200" + dt);
  expect_refused("analyse " + walker + " --dt 1e-200", "--dt = 1e-200" + dt);
  expect_refused("simulate " + walker + " --dt 10", "--dt = 10" + dt);          // was accepted past sim.dt's 0.1
  expect_refused("simulate " + walker + " --dt nan", "--dt = nan" + dt);        // was exit 0, outcome ode_error
  expect_refused("simulate " + walker + " --seconds nan", "--seconds = nan: expected a number in [0, 1e+07] (time units)");  // hung
  expect_refused("simulate " + walker + " --sample-interval nan --out " + pdw_test::TestFolder().path().string(),
                 "--sample-interval = nan: expected a number in [1e-06, 1e+06] (time units)");  // wrote 4 MB for 3 steps
  // Rows on integration steps (issue 26, probe 7): 1e-6 wrote rows 0.001 apart and recorded 1e-06.
  for (const char* interval : {"1e-6", "0.0015"})
    expect_refused("simulate " + walker + " --sample-interval " + interval + " --out " + pdw_test::TestFolder().path().string(),
                   "sample_interval = " + std::string(interval == std::string("1e-6") ? "1e-06" : interval) +
                       ", expected 0 (none) or a whole number of time steps dt = 0.001");
  expect_refused("simulate " + walker + " --steps abc", "--steps = abc: expected a whole number in [0, 10000000] (steps)");
}

TEST(BadInput, EvolveFlagsGetTheirConfigKeysRanges) {
  const pdw_test::TestFolder out;
  const std::string evolve = "evolve --config " + tiny + " --out " + out.path().string();
  expect_refused(evolve + " --generations -1", "--generations = -1: expected a whole number in [0, 10000000]");  // ran forever
  expect_refused(evolve + " --seed -1", "--seed = -1: expected a whole number in [0, 9223372036854775807]");
  expect_refused(evolve + " --threads -1", "--threads = -1: expected a whole number in [0, 1024]");  // "vector::reserve"
  expect_refused(evolve + " --threads 5000", "--threads = 5000: expected a whole number in [0, 1024]");
  EXPECT_FALSE(fs::exists(out / "evolution.csv"));
}

TEST(BadInput, RenderTakesNoZeroOrNanForItsDefault) {
  const pdw_test::TestFolder out;
  const std::string render = "render " + walker + " --out " + (out / "gait.mp4").string() + " --size 64x64";
  const std::string seconds = ": expected a number in [0.001, 600] (time units)";
  expect_refused(render + " --seconds 0", "--seconds = 0" + seconds);  // was 10 time units
  expect_refused(render + " --seconds nan", "--seconds = nan" + seconds);
  expect_refused(render + " --steps 0", "--steps = 0: expected a whole number in [1, 10000000] (steps)");
  expect_refused(render + " --fps 1e308", "render setting fps = 1e+308: expected in (0, 1000]");  // 309 digits
  EXPECT_TRUE(fs::is_empty(out.path()));
}

// Flags that each pass but ask for unbounded memory (issue 26, probe 6: 1e8 basin starts took
// 7.3 GB and growing, --tiles 100000 bad_alloc, --tiles -1 refused with exit 1 only after the
// simulation, 8192x8192 at MSAA 4 5.6 GB for 3 frames, --seconds 1e6 a scene per frame for 3e7
// frames): each refused at once with exit 2, before anything is simulated or written.
TEST(BadInput, FlagsThatTogetherAskForUnboundedMemoryAreRefusedBeforeAnyWork) {
  const pdw_test::TestFolder out;
  expect_refused("basin " + walker + " --theta 0.2:0.3:n10000 --push 0.1:0.2:n10000 --out " + (out / "basin").string(),
                 "--theta x --push: 10000 x 10000 values give 1e+08 starts, more than the limit of 1000000: use a larger STEP or a shorter range");
  const std::string render = "render " + walker + " --out " + (out / "gait.mp4").string() + " --size 64x64";
  const std::string strip = render + " --filmstrip " + (out / "f.png").string();
  expect_refused(strip + " --tiles -1", "--tiles = -1: expected a whole number in [2, 64]");
  expect_refused(strip + " --tiles 100000", "--tiles = 100000: expected a whole number in [2, 64]");
  expect_refused(render + " --seconds 1e6", "--seconds = 1e6: expected a number in [0.001, 600] (time units)");
  expect_refused("render " + walker + " --out " + (out / "gait.mp4").string() + " --size 8192x8192 --msaa 4",
                 "render setting width x height = 8192x8192 (msaa_samples 4, queue_frames 4): expected a render within the "
                 "memory limit of 2.15 GB, but it needs about 6.09 GB: use a smaller size or fewer samples");
  EXPECT_TRUE(fs::is_empty(out.path()));
}

TEST(BadInput, ZeroRobustnessCandidatesIsRefusedNotTakenForOne) {
  const pdw_test::TestFolder out;
  std::ofstream(out / "zero.toml") << "[robustness]\ncandidates = 0\n";
  expect_refused("evolve --config " + (out / "zero.toml").string() + " --out " + (out / "run").string(),
                 "key 'robustness.candidates' = 0: expected a whole number in [1, 1000]");
}

TEST(BadInput, WalkerFilesNestedDeepWithRepeatedKeysOrAFolder) {
  const pdw_test::TestFolder dir;
  std::ifstream in(walker);
  nlohmann::json w = nlohmann::json::parse(in);
  std::string text = w.dump();
  text.pop_back();
  std::ofstream(dir / "deep.json") << text + ", \"deep\": " + std::string(1000000, '[') + std::string(1000000, ']') + "}";
  expect_refused("simulate " + (dir / "deep.json").string() + " --steps 1",  // was a segmentation fault
                 "walker file '" + (dir / "deep.json").string() + "': nested deeper than 64 levels");
  std::string twice = w.dump();
  twice.insert(twice.rfind("\"slope\""), "\"slope\": 0.2, ");  // the top-level key, sorted last
  std::ofstream(dir / "twice.json") << twice;
  expect_refused("simulate " + (dir / "twice.json").string() + " --steps 1", "duplicate key 'slope'");  // last one won
  std::string huge = w.dump();
  huge.insert(huge.find("\"gravity\":") + 10, "1e400, \"x\": ");
  std::ofstream(dir / "huge.json") << huge;
  expect_refused("simulate " + (dir / "huge.json").string() + " --steps 1",
                 "walker file '" + (dir / "huge.json").string() + "': not valid JSON");  // no file name before
  expect_refused("analyse " + dir.path().string(),
                 "walker file '" + dir.path().string() + "': is a folder, expected a file");  // "not valid JSON"
}

TEST(BadInput, AnalyseFlagsPrintTheirValueAsTyped) {
  expect_refused("analyse --model simplest --slope 1e308", "--slope = 1e308: expected a number in [0, 0.1] (rad)");
  expect_refused("analyse --model simplest --slope 0", "--slope = 0.0: expected 0 < G < 0.1 (rad)");
  expect_refused("analyse --model simplest --steps abc", "--steps = abc: expected a whole number in [1, 10000000] (steps)");
  expect_refused("analyse --model simplest --fd-step nan", "--fd-step = nan: expected a number in [1e-12, 1] (section units)");
}

TEST(BadInput, AStallIsNotCalledAFall) {
  const pdw_test::TestFolder dir;
  std::ifstream in(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.1-rest.json");
  nlohmann::json w = nlohmann::json::parse(in);
  w["slope"] = 0.0;  // stands still on a level floor
  std::ofstream(dir / "level.json") << w.dump();
  expect_refused("analyse " + (dir / "level.json").string() + " --steps 3 --assert-periodic",
                 "not periodic and stable: stalled during step 1 (after 0 complete steps)", 1);
}

TEST(BadInput, AResumeWithOtherSettingsIsRefusedNamingThem) {
  const pdw_test::TestFolder dir;
  const std::string out = " --out " + (dir / "run").string();
  ASSERT_EQ(pdw("evolve --config " + tiny + out).code, 0);
  const std::string evolution = pdw_test::read(dir / "run" / "evolution.csv");
  // The GA carried on at the checkpoint's population while config.json said the flag's.
  expect_refused("evolve --config " + tiny + out + " --resume --population 6",
                 "--resume: the run was made with other settings (" + (dir / "run" / "config.json").string() +
                     "):\n  ga.population = 4 in the run, 6 now");
  // Another config, same seed: the robustness check used the new required_steps.
  write_tiny_with(dir / "other.toml", "required_steps = 2", "required_steps = 5");
  expect_refused("evolve --config " + (dir / "other.toml").string() + out + " --resume",
                 "robustness.required_steps = 2 in the run, 5 now");
  EXPECT_EQ(pdw_test::read(dir / "run" / "evolution.csv"), evolution);
  // The settings a resume may change: how far it goes and on how many threads.
  const CommandRun further = pdw("evolve --config " + tiny + out + " --resume --generations 2 --threads 1");
  EXPECT_EQ(further.code, 0) << further.output;
}

// A fresh run into a folder that holds one (probe 3 of issue 26): was accepted, replacing a
// 150-generation checkpoint with generation 2; now refused with the flags that continue or
// replace it, the run as it was.  pdw run likewise.
TEST(BadInput, AFreshRunOverAFinishedOneIsRefusedUnlessResumedOrForced) {
  const pdw_test::TestFolder dir;
  const std::string out = " --out " + (dir / "run").string();
  ASSERT_EQ(pdw("evolve --config " + tiny + out).code, 0);
  const std::string checkpoint = pdw_test::read(dir / "run" / "checkpoint.json");
  const std::string refused = "'" + (dir / "run").string() + "' holds an evolution run (" + (dir / "run" / "checkpoint.json").string() +
                              "): a fresh run would overwrite it; resume it, or replace it (--resume continues it, --force replaces it)";
  expect_refused("evolve --config " + tiny + out + " --seed 9", refused);
  expect_refused("run --no-video --config " + tiny + out, refused);
  EXPECT_EQ(pdw_test::read(dir / "run" / "checkpoint.json"), checkpoint);
  EXPECT_NE(pdw("evolve --config " + tiny + out + " --resume --force").code, 0);
  const CommandRun forced = pdw("evolve --config " + tiny + out + " --seed 9 --force");
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_NE(pdw_test::read(dir / "run" / "checkpoint.json"), checkpoint);
}

// A stage name with terminal escapes (ESC ] 0 ; retitles the window, ESC [ 2 J clears it) went
// raw to the terminal in evolve's progress lines; it is printed escaped.
TEST(BadInput, ControlCharactersInNamesReachTheTerminalEscaped) {
  const pdw_test::TestFolder dir;
  write_tiny_with(dir / "escapes.toml", "name = \"walk\"", "name = \"\\u001b]0;owned\\u0007walk\\u001b[2J\"");
  const CommandRun r = pdw("evolve --config " + (dir / "escapes.toml").string() + " --out " + (dir / "run").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stage \\x1b]0;owned\\x07walk\\x1b[2J"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.output.find('\x07'), std::string::npos);
}

}  // namespace
