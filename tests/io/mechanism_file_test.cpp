// Walker files for the exact model: the shipped compass gait, gene files mapped onto the
// mechanism, and every kind of bad input named with its key, value and expectation.
#include "io/mechanism_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace pdw::io {
namespace {

std::string compass(const std::string& replace_from = "", const std::string& replace_to = "") {
  std::string text = R"({
    "format": "pdw-walker/1",
    "mechanism": {
      "thigh": { "length": 0.5, "mass": 5.0, "com_along": 0.5, "com_across": 0.0, "inertia": 0.0 },
      "shank": { "length": 0.5, "mass": 0.0, "com_along": 0.0, "com_across": 0.0, "inertia": 0.0 },
      "foot": { "radius": 0.0, "forward": 0.0 },
      "hip_mass": 10.0, "knees": "locked" },
    "slope": 0.0525, "gravity": 9.81,
    "start": { "stance_thigh": 0.27, "swing_thigh": -0.27, "swing_knee": 0.0,
               "stance_thigh_rate": -1.2, "swing_thigh_rate": -0.4, "swing_knee_rate": 0.0 },
    "ignore_mid_stance_scuff": true })";
  if (!replace_from.empty()) {
    const auto at = text.find(replace_from);
    EXPECT_NE(at, std::string::npos) << replace_from;
    text.replace(at, replace_from.size(), replace_to);
  }
  return text;
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_kneed_walker(text, "w.json");
    FAIL() << "accepted; expected an error containing: " << fragment;
  } catch (const WalkerFileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("walker file 'w.json'"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(MechanismFile, TheShippedCompassGaitReads) {
  const KneedWalkerFile f = load_kneed_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/compass-gait.json");
  EXPECT_FALSE(f.genes);
  EXPECT_TRUE(f.mechanism.knees_locked);
  EXPECT_DOUBLE_EQ(f.mechanism.hip_mass, 10.0);
  EXPECT_DOUBLE_EQ(f.mechanism.thigh.mass, 5.0);
  EXPECT_DOUBLE_EQ(f.mechanism.leg_length(), 1.0);
  EXPECT_DOUBLE_EQ(f.mechanism.gravity, 9.81);
  EXPECT_TRUE(f.ignore_mid_stance_scuff);
  EXPECT_TRUE(f.start.on_section);
  EXPECT_DOUBLE_EQ(f.start.state.q[0], 0.27);
  EXPECT_DOUBLE_EQ(f.start.state.rate[2], -0.4);
  // The ODE walker's reader refuses it, pointing to the model that can.
  try {
    load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/compass-gait.json");
    FAIL();
  } catch (const WalkerFileError& e) {
    EXPECT_NE(std::string(e.what()).find("only the exact model simulates it"), std::string::npos) << e.what();
  }
}

TEST(MechanismFile, AGeneFileIsTheOdeWalkersBodies) {
  const KneedWalkerFile f = load_kneed_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.05-push.json");
  ASSERT_TRUE(f.genes);
  EXPECT_FALSE(f.start.on_section);  // section 4's start, both feet down
  EXPECT_DOUBLE_EQ(f.mechanism.foot.radius, f.genes->genes.sphere_radius);
  EXPECT_DOUBLE_EQ(f.mechanism.slope, 0.05);
}

// Hsu Chen's walker: the bilateral latch reads, and writes back as it was read.
TEST(MechanismFile, TheBilateralLatchReadsAndRoundTrips) {
  const KneedWalkerFile f = load_kneed_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/hsu-chen-kneed.json");
  EXPECT_TRUE(f.mechanism.stance_knee_latch);
  EXPECT_TRUE(f.mechanism.latch_holds_heel_strike);
  EXPECT_FALSE(f.mechanism.knees_locked);
  EXPECT_TRUE(f.start.state.latched[0]);  // the stance knee starts latched
  EXPECT_EQ(mechanism_to_json(f.mechanism)["knees"], "bilateral_latch");
  std::ifstream in(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/hsu-chen-kneed.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("bilateral_latch"), 15, "stance_latch");
  const KneedWalkerFile stops = parse_kneed_walker(text, "w.json");
  EXPECT_TRUE(stops.mechanism.stance_knee_latch);
  EXPECT_FALSE(stops.mechanism.latch_holds_heel_strike);
  EXPECT_EQ(mechanism_to_json(stops.mechanism)["knees"], "stance_latch");
}

TEST(MechanismFile, BadInputIsNamed) {
  expect_error(compass("\"hip_mass\": 10.0", "\"hip_mass\": 10.0, \"torso\": 1"), "unknown key 'mechanism.torso'");
  expect_error(compass("\"hip_mass\": 10.0, ", ""), "missing key 'mechanism.hip_mass'");
  expect_error(compass("\"knees\": \"locked\"", "\"knees\": \"stiff\""),
               "'mechanism.knees' is \"stiff\", expected \"free\", \"locked\", \"stance_latch\" or \"bilateral_latch\"");
  expect_error(compass("\"knees\": \"locked\"", "\"knees\": \"latch\""), "'mechanism.knees' is \"latch\", expected");
  expect_error(compass("\"knees\": \"locked\"", "\"knees\": true"), "'mechanism.knees' is true, expected");
  expect_error(compass("\"mass\": 5.0", "\"mass\": \"5\""), "'mechanism.thigh.mass' is \"5\", expected a number");
  expect_error(compass("\"mass\": 5.0", "\"mass\": -5.0"), "thigh.mass = -5, expected a mass >= 0");
  expect_error(compass("\"knees\": \"locked\"", "\"knees\": \"free\""), "shank inertia about the knee");
  expect_error(compass(", \"swing_knee_rate\": 0.0", ""), "missing key 'start.swing_knee_rate'");
  expect_error(compass("\"ignore_mid_stance_scuff\": true", "\"ignore_mid_stance_scuff\": 1"),
               "'ignore_mid_stance_scuff' is 1, expected true or false");
  expect_error(compass("\"gravity\": 9.81", "\"gravity\": 0"), "gravity = 0, expected > 0");
  expect_error("[1, 2]", "expected a JSON object");
  expect_error("{", "not valid JSON");
}

}  // namespace
}  // namespace pdw::io
