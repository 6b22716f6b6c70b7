#include "io/walker_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;

json valid() { return walker_to_json(Walker{}); }

std::string error_of(const json& doc) {
  try {
    parse_walker(doc.dump(), "w.json");
  } catch (const WalkerFileError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_text(const std::string& text) {
  try {
    parse_walker(text, "w.json");
  } catch (const WalkerFileError& e) {
    return e.what();
  }
  return "";
}

TEST(WalkerFile, RoundTripsBitForBit) {
  Walker w;
  w.genes.theta = 0.3 / 7;  // not a short decimal
  w.slope = 0.1974;
  w.options.initial_push = 0.31;
  w.options.stance_knee_latch = true;
  const WalkerFile back = parse_walker(walker_to_json(w).dump(), "x");
  EXPECT_EQ(to_array(back.walker.genes), to_array(w.genes));
  EXPECT_EQ(back.walker.slope, w.slope);
  EXPECT_EQ(back.walker.options.initial_push, w.options.initial_push);
  EXPECT_TRUE(back.walker.options.stance_knee_latch);
}

TEST(WalkerFile, ShippedPaperWalkerLoads) {
  const WalkerFile f = load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/counterexamples/paper-table1.json");
  EXPECT_EQ(to_array(f.walker.genes), to_array(Genes{}));
  EXPECT_EQ(f.walker.slope, 0.2974);
  EXPECT_EQ(f.walker.gravity, 0.5099);
}

TEST(WalkerFile, MissingGene) {
  json d = valid();
  d["genes"].erase("theta");
  EXPECT_EQ(error_of(d), "walker file 'w.json': missing key 'genes.theta' (a number)");
}

TEST(WalkerFile, WrongType) {
  json d = valid();
  d["genes"]["shank_width"] = "wide";
  EXPECT_EQ(error_of(d), "walker file 'w.json': 'genes.shank_width' is \"wide\", expected a number");
  d = valid();
  d["options"]["stance_knee_latch"] = 1;
  EXPECT_NE(error_of(d).find("options.stance_knee_latch"), std::string::npos);
}

TEST(WalkerFile, OutOfRangeUnlessAllowed) {
  json d = valid();
  d["genes"]["sphere_radius"] = 0.5;
  EXPECT_NE(error_of(d).find("gene 'sphere_radius' = 0.5 is outside its range [0.1, 0.4]"), std::string::npos);
  const WalkerFile f = parse_walker(d.dump(), "w.json", true);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.walker.genes.sphere_radius, 0.5);
}

TEST(WalkerFile, UnknownKeys) {
  json d = valid();
  d["genes"]["toe_length"] = 0.1;
  EXPECT_NE(error_of(d).find("unknown key 'genes.toe_length'"), std::string::npos);
  d = valid();
  d["colour"] = "red";
  EXPECT_NE(error_of(d).find("unknown key 'colour'"), std::string::npos);
}

TEST(WalkerFile, BadJsonAndBadTopLevel) {
  EXPECT_THROW(parse_walker("{\"genes\": ", "w.json"), WalkerFileError);
  EXPECT_THROW(parse_walker("[1, 2]", "w.json"), WalkerFileError);
  EXPECT_THROW(load_walker_file("/nonexistent/w.json"), WalkerFileError);
}

// Inputs that got through before io/input_file.hpp: each now a message naming the file.
TEST(WalkerFile, JsonNestedAMillionDeepIsRefusedNotASegfault) {
  std::string text = valid().dump();
  text.pop_back();
  text += ", \"provenance\": " + std::string(1000000, '[') + std::string(1000000, ']') + "}";
  EXPECT_EQ(error_of_text(text), "walker file 'w.json': nested deeper than 64 levels (arrays and objects inside each other)");
}

TEST(WalkerFile, AKeyGivenTwiceIsRefusedNotLastOneWins) {
  std::string text = valid().dump();
  text.insert(text.find("\"theta\""), "\"theta\": 0.2, ");
  EXPECT_EQ(error_of_text(text), "walker file 'w.json': duplicate key 'genes.theta'");
}

TEST(WalkerFile, ANumberTooLargeForADoubleNamesTheFile) {
  std::string text = valid().dump();
  text.replace(text.find("0.2974"), 6, "1e400");
  EXPECT_EQ(error_of_text(text).rfind("walker file 'w.json': not valid JSON: ", 0), 0u) << error_of_text(text);
}

TEST(WalkerFile, GenesOfTheWrongTypeAreNotCalledMissing) {
  json doc = valid();
  doc["genes"] = json::array();
  EXPECT_EQ(error_of(doc), "walker file 'w.json': 'genes' is [], expected an object of the 11 genes, e.g. {\"sphere_radius\": 0.2363, ...}");
  doc.erase("genes");
  EXPECT_EQ(error_of(doc), "walker file 'w.json': missing object 'genes' (the 11 genes)");
}

TEST(WalkerFile, ALongWrongValueIsShownCutShort) {
  json doc = valid();
  doc["genes"]["theta"] = std::string(10000, 'x');
  const std::string e = error_of(doc);
  EXPECT_LT(e.size(), 150u) << e;
  EXPECT_NE(e.find("'genes.theta' is \"xxx"), std::string::npos) << e;
}

TEST(WalkerFile, AFolderOrAnEndlessDeviceIsNotAWalkerFile) {
  const pdw_test::TestFolder dir;
  try {
    load_walker_file(dir.path());
    FAIL();
  } catch (const WalkerFileError& e) {
    EXPECT_EQ(std::string(e.what()), "walker file '" + dir.path().string() + "': is a folder, expected a file");
  }
  try {
    load_walker_file("/dev/zero");
    FAIL();
  } catch (const WalkerFileError& e) {
    EXPECT_EQ(std::string(e.what()), "walker file '/dev/zero': is larger than 16 MiB (the most a walker file may have)");
  }
}

TEST(WalkerFile, ThetaMaxWidensThetaOnly) {
  json d = valid();
  d["genes"]["theta"] = 0.5;
  EXPECT_NE(error_of(d).find("'theta'"), std::string::npos);
  d["theta_max"] = 0.6;
  EXPECT_EQ(parse_walker(d.dump(), "w.json").walker.genes.theta, 0.5);
  d["theta_max"] = 0.1;
  EXPECT_NE(error_of(d).find("theta_max"), std::string::npos);
}

}  // namespace
}  // namespace pdw::io
