// Every walker in assets/walkers walks the steps its provenance claims (walks_steps), by its own
// model at its default settings (models/registry.hpp): the gene walkers in ODE at the default dt
// (the paper's Table 1 walker claims its 2 steps and its fall), the mechanism files in the exact
// model, the rimless wheel by its own flow.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "models/registry.hpp"

namespace pdw {
namespace {

TEST(ShippedWalkers, EachWalksTheStepsItClaims) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PDW_SOURCE_ROOT) + "/assets/walkers")) {
    if (entry.path().extension() != ".json") continue;
    const nlohmann::json doc = nlohmann::json::parse(std::ifstream(entry.path()));
    ASSERT_TRUE(doc.contains("provenance") && doc["provenance"].contains("walks_steps")) << entry.path();
    const int claimed = doc["provenance"]["walks_steps"].get<int>();
    const bool then_falls = doc["provenance"].value("then", std::string()) == "fell";
    const auto model = models::open_walker_file(entry.path().string());
    const models::Trajectory t = model->simulate({.max_steps = then_falls ? 0 : claimed, .max_time = then_falls ? 60.0 : 0.0});
    EXPECT_EQ(t.steps, claimed) << entry.path() << ": " << t.reason;
    EXPECT_EQ(t.outcome, then_falls ? "fell" : "walking") << entry.path() << ": " << t.reason;
    ++checked;
  }
  EXPECT_GE(checked, 9);
}

}  // namespace
}  // namespace pdw
