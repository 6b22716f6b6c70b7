#include "commands/simulate.hpp"

#include <chrono>
#include <cmath>

#include "commands/failure.hpp"
#include "io/output_schema.hpp"
#include "io/sim_outputs.hpp"
#include "models/registry.hpp"

namespace pdw::commands {

double sample_interval(const SimulateRequest& r) {
  if (r.sample_interval) return *r.sample_interval;
  constexpr double default_interval = 0.01;
  return std::max(1.0, std::round(default_interval / r.sim.dt)) * r.sim.dt;
}

SimulateResult simulate(const SimulateRequest& r) {
  const auto model = models::open_walker_file(r.walker.file, {.model = r.model, .allow_out_of_range = r.walker.allow_out_of_range, .sim = r.sim});
  return simulate(*model, r, r.walker.file);
}

SimulateResult simulate(const models::Model& model, const SimulateRequest& r, const std::string& walker_file) {
  if (r.sim.max_steps == 0 && r.seconds == 0.0)
    bad_request("pdw simulate: give " + field("steps") + " or " + field("seconds") + " a positive value, or the run never ends");
  // A user asking for N steps gets N steps: the time limit applies only when asked for (or when
  // nothing else would end the walk).  The stall and fall guards still end a walk that stops.
  const models::SimulationLimits limits{.max_steps = r.sim.max_steps,
                                        .max_time = r.seconds.value_or(r.sim.max_steps > 0 ? 0.0 : 60.0),
                                        .sample_interval = r.out.empty() && !r.keep_trajectory ? 0.0 : sample_interval(r),
                                        .section_rows = r.section_rows && !r.out.empty()};
  const auto t0 = std::chrono::steady_clock::now();
  SimulateResult result{model.name(), model.simulate(limits), {}, model.warnings(), {}};
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  result.summary = result.walk.summary;
  result.summary["walker_file"] = walker_file;
  result.summary["wall_time"] = wall;
  result.summary["sim_seconds_per_wall_second"] = wall > 0 ? result.walk.time / wall : 0.0;
  if (!r.out.empty()) {
    const models::Trajectory& t = result.walk;
    io::write_simulation(r.out, {t.columns, t.rows, t.events}, result.summary);
    namespace file = io::schema::file;
    result.written = {r.out / file::summary_json, r.out / file::trajectory_csv, r.out / file::events_csv};
  }
  return result;
}

}  // namespace pdw::commands
