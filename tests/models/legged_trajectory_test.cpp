// models/legged_trajectory: the legged walkers' trajectory through the interface writes the same
// trajectory.csv and summary fields, byte for byte, as their SimResult always did.
#include "models/legged_trajectory.hpp"

#include <gtest/gtest.h>

#include "evolve/kneed_walk.hpp"
#include "io/mechanism_file.hpp"
#include "io/sim_outputs.hpp"
#include "io/sim_settings_json.hpp"

namespace {

TEST(LeggedTrajectory, WritesTheSameTrajectoryCsvAsTheSimResult) {
  const pdw::io::KneedWalkerFile file =
      pdw::io::load_kneed_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/compass-gait.json");
  pdw::SimSettings s;
  s.max_steps = 3;
  s.max_time = 0;
  s.sample_interval = 0.01;
  const pdw::SimResult r = pdw::evolve::simulate_kneed(pdw::io::kneed_walker(file), s);
  ASSERT_GT(r.samples.size(), 50u);
  const pdw::models::Trajectory t = pdw::models::legged_trajectory(r, nullptr, nullptr, s);
  EXPECT_EQ(pdw::io::trajectory_csv(t.columns, t.rows), pdw::io::trajectory_csv(r.samples));
  EXPECT_EQ(pdw::io::events_csv(t.events), pdw::io::events_csv(r.events));
  nlohmann::json summary = pdw::io::summary_json(r);
  summary["walker"] = nullptr;
  summary["model"] = nullptr;
  summary["settings"] = pdw::io::to_json(s);
  EXPECT_EQ(t.summary.dump(), summary.dump());
  EXPECT_EQ(t.outcome, "walking");
  EXPECT_EQ(t.steps, 3);
}

}  // namespace
