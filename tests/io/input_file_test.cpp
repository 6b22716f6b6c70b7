// The limits every reader of a user's file goes through (io/input_file.hpp): folders, oversized
// files and devices, JSON nested without end, keys given twice.
#include "io/input_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>

#include "io/experiment_config_json.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/ga_checkpoint.hpp"
#include "io/mechanism_file.hpp"
#include "io/walker_file.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

std::string error_of_call(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(InputFile, AFolderIsNotAFile) {
  const pdw_test::TestFolder dir;
  EXPECT_EQ(error_of_call([&] { read_input_file(dir.path(), 100, "walker file"); }), "is a folder, expected a file");
}

TEST(InputFile, AFileOverTheLimitIsRefusedBeforeItIsRead) {
  const pdw_test::TestFolder dir;
  const auto big = dir / "big.json";
  std::ofstream(big).close();
  std::filesystem::resize_file(big, (std::size_t{3} << 20) + 1);  // sparse: nothing is written
  EXPECT_EQ(error_of_call([&] { read_input_file(big, std::size_t{3} << 20, "walker file"); }),
            "is larger than 3 MiB (the most a walker file may have)");
}

TEST(InputFile, ADeviceIsReadOnlyUpToTheLimit) {
  EXPECT_EQ(error_of_call([&] { read_input_file("/dev/zero", std::size_t{1} << 20, "config"); }),
            "is larger than 1 MiB (the most a config may have)");
  EXPECT_EQ(read_input_file("/dev/null", 10, "config"), "");
}

TEST(InputFile, AMissingFileCannotBeOpened) {
  const pdw_test::TestFolder dir;
  EXPECT_EQ(error_of_call([&] { read_input_file(dir / "absent.json", 100, "walker file"); }), "cannot be opened");
}

TEST(InputFile, ReadsTheWholeFile) {
  const pdw_test::TestFolder dir;
  std::string text(200000, 'x');
  text[123456] = '\0';  // binary content comes back unchanged
  std::ofstream(dir / "f", std::ios::binary) << text;
  EXPECT_EQ(read_input_file(dir / "f", text.size(), "walker file"), text);
}

TEST(JsonInput, NestingDeeperThanTheLimitIsRefusedWithoutExhaustingTheStack) {
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  EXPECT_EQ(error_of_call([&] { parse_json_input(deep); }), "nested deeper than 64 levels (arrays and objects inside each other)");
  const std::string at_limit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(parse_json_input(at_limit));
  EXPECT_THROW(parse_json_input("[" + at_limit + "]"), InputError);
}

TEST(JsonInput, AKeyGivenTwiceInOneObjectIsRefusedByItsPath) {
  EXPECT_EQ(error_of_call([] { parse_json_input(R"({"genes": {"theta": 0.1, "theta": 0.2}})"); }), "duplicate key 'genes.theta'");
  EXPECT_EQ(error_of_call([] { parse_json_input(R"({"population": [{"genes": 1}, {"genes": 1, "genes": 2}]})"); }),
            "duplicate key 'population[].genes'");
  EXPECT_EQ(error_of_call([] { parse_json_input(R"({"a": 1, "a": 1})"); }), "duplicate key 'a'");
  // The same key in different objects is no repetition.
  EXPECT_NO_THROW(parse_json_input(R"({"a": {"x": 1}, "b": {"x": 1}, "c": [{"x": 1}, {"x": 2}]})"));
}

TEST(JsonInput, BadJsonAndOverflowingNumbersSaySo) {
  EXPECT_NE(error_of_call([] { parse_json_input("{\"a\": "); }).find("not valid JSON: "), std::string::npos);
  EXPECT_NE(error_of_call([] { parse_json_input("{\"a\": 1e400}"); }).find("not valid JSON: "), std::string::npos);
  EXPECT_NE(error_of_call([] { parse_json_input("{\"a\": 1e400}"); }).find("1e400"), std::string::npos);
}

TEST(JsonInput, ANulByteOrAnythingAfterTheValueIsRefused) {
  using namespace std::string_literals;
  EXPECT_EQ(error_of_call([] { parse_json_input("{\"a\": 1}\0garbage"s); }), "not valid JSON: a NUL byte at offset 8 (JSON is text)");
  EXPECT_EQ(error_of_call([] { parse_json_input("{\"a\": \"x\0y\"}"s); }), "not valid JSON: a NUL byte at offset 8 (JSON is text)");
  EXPECT_NE(error_of_call([] { parse_json_input("{\"a\": 1} garbage"); }).find("not valid JSON"), std::string::npos);
  EXPECT_EQ(parse_json_input("{\"a\": 1}\n  \n"), nlohmann::json({{"a", 1}}));
}

// Every JSON file a user gives, with a NUL and garbage after its valid content (each was read as
// the valid part): a walker file, a run's config.json, a checkpoint.  Each is refused naming it.
TEST(JsonInput, EveryJsonFileWithANulAfterItIsRefusedByName) {
  const pdw_test::TestFolder dir;
  const auto with_nul = [&](const std::filesystem::path& from, const std::string& name) {
    std::ifstream in(from, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto to = dir / name;
    std::ofstream(to, std::ios::binary) << text << '\0' << "garbage";
    return to;
  };
  const auto expect_refused = [](const std::function<void()>& load, const std::filesystem::path& file) {
    try {
      load();
      ADD_FAILURE() << file << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("a NUL byte at offset"), std::string::npos) << e.what();
    }
  };
  const auto walker = with_nul(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.1-push.json", "w.json");
  expect_refused([&] { load_walker_file(walker); }, walker);
  expect_refused([&] { load_kneed_walker_file(walker); }, walker);
  const auto plain_config = dir / "plain.json";
  std::ofstream(plain_config) << to_json(evolve::paper_config()).dump(2);
  const auto config = with_nul(plain_config, "config.json");
  expect_refused([&] { load_experiment_config(config); }, config);
  ga::GaState state;  // as tests/io/run_folder_test.cpp makes one
  state.seed = 7;
  state.rng = {1, 2, 3, 4};
  state.metric_names = {"steps"};
  state.outcome_names = {"walking", "exception"};
  state.outcome_totals = {2, 0};
  state.population = {{{0.5, 0.25}, {1.5, {3}, 0, false}}};
  state.best_per_stage = {{0, 0, state.population[0]}};
  state.history.push_back({0, 0, "walk", 1.5, 1.5, 0.0, {3}, {1, 0}, 0, 1, 1, false});
  write_ga_checkpoint(dir / "plain-checkpoint.json", state);
  const auto checkpoint = with_nul(dir / "plain-checkpoint.json", "checkpoint.json");
  EXPECT_NO_THROW(read_ga_checkpoint(dir / "plain-checkpoint.json"));
  expect_refused([&] { read_ga_checkpoint(checkpoint); }, checkpoint);
}

// A config that sets nothing (empty, or comments only) would run the paper's full experiment
// without a word: refused, pointing at the file that means that.
TEST(ConfigInput, AnEmptyOrCommentOnlyConfigIsRefused) {
  const pdw_test::TestFolder dir;
  for (const std::string text : {"", "# only a comment\n\n", "{}"}) {
    const auto path = dir / (text == "{}" ? "empty.json" : "empty.toml");
    std::ofstream(path) << text;
    try {
      load_experiment_config(path);
      ADD_FAILURE() << "'" << text << "' was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "config '" + path.string() +
                                           "' sets no key (it is empty or only comments); the paper's full experiment is "
                                           "assets/configs/paper.toml, every key at the paper's value");
    }
  }
  EXPECT_NO_THROW(load_experiment_config(std::string(PDW_SOURCE_ROOT) + "/assets/configs/paper.toml"));
}

}  // namespace
}  // namespace pdw::io
