// The limits every reader of a user's file goes through (io/input_file.hpp): folders, oversized
// files and devices, JSON nested without end, keys given twice.
#include "io/input_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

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

}  // namespace
}  // namespace pdw::io
