// models/registry: a walker file opens as the model it names or implies; --model picks between a
// gene walker's two models and nothing else; every shipped walker file still reads.
#include "models/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/walker_file.hpp"
#include "models/simplest/simplest_model.hpp"
#include "shared/walker_folder.hpp"

namespace {

using namespace pdw::models;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Registry, EveryShippedWalkerOpensAsTheModelItsContentImplies) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(pdw_test::shipped_walkers_dir)) {
    if (entry.path().extension() != ".json") continue;  // the counterexamples' folder and README
    const std::string path = entry.path().string();
    const nlohmann::json doc = nlohmann::json::parse(text_of(path));
    const std::string expected = doc.contains("model") ? doc["model"].get<std::string>()
                                 : doc.contains("mechanism") ? "mechanism"
                                                             : "ode_walker";
    const auto m = open_walker_file(path, {.allow_out_of_range = true});
    EXPECT_EQ(m->name(), expected) << path;
    EXPECT_FALSE(m->section_coordinates().empty()) << path;
    EXPECT_EQ(m->slope(), doc["slope"].get<double>()) << path;
    ++files;
  }
  EXPECT_GE(files, 16);
}

TEST(Registry, AGeneWalkerHasTwoModelsAndModelPicksOne) {
  const std::string file = pdw_test::shipped_walkers_dir + "slope0.05-push.json";
  EXPECT_EQ(open_walker_file(file)->name(), "ode_walker");
  EXPECT_EQ(open_walker_file(file, {.model = "kneed"})->name(), "mechanism");
  EXPECT_EQ(open_walker_file(file, {.gene_walker = "kneed"})->name(), "mechanism");
  EXPECT_EQ(open_walker_file(file, {.model = "ode", .gene_walker = "kneed"})->name(), "ode_walker");
  EXPECT_TRUE(open_walker_file(file)->genes());
  EXPECT_FALSE(open_walker_file(file)->start()) << "a gene walker starts from rest, off its section";
  EXPECT_TRUE(open_walker_file(pdw_test::shipped_walkers_dir + "compass-gait.json")->start());
  EXPECT_FALSE(open_walker_file(pdw_test::shipped_walkers_dir + "compass-gait.json")->genes());
}

TEST(Registry, TheModelFieldNamesTheModelAndTheReadersNeverSeeIt) {
  nlohmann::json doc = nlohmann::json::parse(text_of(pdw_test::shipped_walkers_dir + "slope0.05-push.json"));
  const auto plain = parse_walker_model(doc.dump(), "plain.json");
  doc["model"] = "genes";
  const auto named = parse_walker_model(doc.dump(), "named.json");
  EXPECT_EQ(named->name(), "ode_walker");
  ASSERT_EQ(named->parameters().size(), plain->parameters().size());
  for (std::size_t i = 0; i < plain->parameters().size(); ++i) EXPECT_EQ(named->parameters()[i].value, plain->parameters()[i].value);
  doc["model"] = "mechanism";
  EXPECT_EQ(parse_walker_model(doc.dump(), "named.json")->name(), "mechanism");
}

void expect_error(const std::string& text, const OpenOptions& o, const std::string& words) {
  try {
    parse_walker_model(text, "w.json", o);
    ADD_FAILURE() << "no error for " << text;
  } catch (const pdw::io::WalkerFileError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Registry, AFileOfOneModelRefusesAnotherAndAFileOfNoneSaysWhatWasExpected) {
  const std::string compass = text_of(pdw_test::shipped_walkers_dir + "compass-gait.json");
  EXPECT_EQ(parse_walker_model(compass, "c.json", {.model = "kneed"})->name(), "mechanism");  // its own: accepted
  expect_error(compass, {.model = "ode"}, "'w.json': is a mechanism walker, which has one model: model ode");
  expect_error(text_of(pdw_test::shipped_walkers_dir + "rimless-wheel.json"), {.model = "kneed"}, "is a rimless_wheel walker, which has one model");
  expect_error(R"({"slope": 0.1})", {}, "names no model: expected a 'model' key (one of \"ode_walker\", \"mechanism\", \"simplest\", \"rimless_wheel\")");
  expect_error(R"({"model": 3})", {}, "'model' is 3, expected one of");
  expect_error(R"([1])", {}, "expected a JSON object at the top level");
}

TEST(Registry, TheSimplestWalkerOpensFromAFile) {
  const auto m = parse_walker_model(R"({"model": "simplest", "slope": 0.009, "gait": "long"})", "s.json");
  EXPECT_EQ(m->name(), "simplest");
  const Walk w = m->walk(3);
  EXPECT_EQ(w.series.steps(), 3);
  EXPECT_EQ(w.source.at("walker_file"), "s.json");
  const Trajectory t = m->simulate({.max_steps = 3});
  EXPECT_EQ(t.steps, 3);
  ASSERT_EQ(t.rows.size(), 4u);
  // The energy lost at each heel strike is the stride's own figure (the flow between keeps it).
  for (std::size_t n = 0; n < 3; ++n)
    EXPECT_NEAR(t.rows[n].back() - t.rows[n + 1].back(), w.series.energy_lost[n], 1e-10) << n;
  expect_error(R"({"model": "simplest", "slope": 0.2})", {}, "'slope' is 0.2, expected 0 < slope < 0.1");
  expect_error(R"({"model": "simplest", "slope": 0.009, "gait": "medium"})", {}, "'gait' is \"medium\"");
}

// A tiny slope is shown with its digits (1e-9 once read "0.000000", which is in no range).
TEST(Registry, TheSimplestModelShowsATinySlopeWithItsDigits) {
  try {
    simplest::simplest_model(-1e-9);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "slope is -1e-09, expected 0 < slope < 0.1 (rad)");
  }
}

}  // namespace
