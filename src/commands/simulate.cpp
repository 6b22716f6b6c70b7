#include "commands/simulate.hpp"

#include <chrono>

#include "commands/failure.hpp"
#include "evolve/kneed_walk.hpp"
#include "io/mechanism_file.hpp"
#include "io/output_schema.hpp"
#include "io/sim_outputs.hpp"
#include "io/walker_file.hpp"

namespace pdw::commands {
namespace {

// The walker, simulated by the chosen model, with what the summary echoes of it.
struct Simulated {
  SimResult walk;
  nlohmann::json walker, model_settings;
  std::vector<std::string> warnings;
};

Simulated walk(const SimulateRequest& r, const SimSettings& s) {
  if (r.model == "kneed") {
    const io::KneedWalkerFile file = io::load_kneed_walker_file(r.walker.file, r.walker.allow_out_of_range);
    const evolve::KneedWalker walker = io::kneed_walker(file);
    return {evolve::simulate_kneed(walker, s), io::kneed_walker_echo(file), io::kneed_model_echo(walker.settings), file.warnings};
  }
  const io::WalkerFile file = io::load_walker_file(r.walker.file, r.walker.allow_out_of_range);
  return {pdw::simulate(file.walker, s), io::walker_to_json(file.walker), {{"model", "ode"}}, file.warnings};
}

}  // namespace

SimulateResult simulate(const SimulateRequest& r) {
  if (r.sim.max_steps == 0 && r.seconds == 0.0)
    bad_request("pdw simulate: give --steps or --seconds a positive value, or the run never ends");
  SimSettings s = r.sim;
  // A user asking for N steps gets N steps: the time limit applies only when asked for (or when
  // nothing else would end the walk).  The stall and fall guards still end a walk that stops.
  s.max_time = r.seconds.value_or(s.max_steps > 0 ? 0.0 : 60.0);
  s.sample_interval = r.out.empty() ? 0.0 : r.sample_interval;
  const auto t0 = std::chrono::steady_clock::now();
  Simulated sim = walk(r, s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The ODE walker's summary, with the walker and the model as the chosen model knows them.
  SimulateResult result{std::move(sim.walk), {}, std::move(sim.warnings), {}};
  result.summary = io::simulation_summary(result.walk, r.walker.file, Walker{}, s, wall);
  result.summary["walker"] = sim.walker;
  result.summary["model"] = sim.model_settings;
  if (!r.out.empty()) {
    io::write_simulation(r.out, result.walk, result.summary);
    namespace file = io::schema::file;
    result.written = {r.out / file::summary_json, r.out / file::trajectory_csv, r.out / file::events_csv};
  }
  return result;
}

}  // namespace pdw::commands
