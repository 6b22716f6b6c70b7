// pdw simulate WALKER.json: one simulation from the walker's initial condition to its outcome.
#include <chrono>
#include <optional>

#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "evolve/kneed_walk.hpp"
#include "io/output_schema.hpp"
#include "io/sim_outputs.hpp"

namespace {

struct Options {
  pdw::app::WalkerInput walker;
  std::string out, model = "ode";
  std::optional<double> seconds;  // unset: 60, or no limit when --steps is given
  double sample_interval = 0.01;
  pdw::SimSettings sim;           // its max_steps: --steps
};

// The walker, simulated by the chosen model, with what the summary echoes of it.
struct Simulated {
  pdw::SimResult result;
  nlohmann::json walker, model_settings;
};

Simulated simulate(const Options& o, const pdw::SimSettings& s) {
  if (o.model == "kneed") {
    const pdw::io::KneedWalkerFile file = pdw::io::load_kneed_walker_file(o.walker.file, o.walker.allow_out_of_range);
    pdw::app::print_warnings("pdw simulate", file.warnings);
    const pdw::evolve::KneedWalker walker = pdw::io::kneed_walker(file);
    return {pdw::evolve::simulate_kneed(walker, s), pdw::io::kneed_walker_echo(file), pdw::io::kneed_model_echo(walker.settings)};
  }
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker.file, o.walker.allow_out_of_range);
  pdw::app::print_warnings("pdw simulate", file.warnings);
  return {pdw::simulate(file.walker, s), pdw::io::walker_to_json(file.walker), {{"model", "ode"}}};
}

void run(const Options& o) {
  pdw::SimSettings s = o.sim;
  // A user asking for N steps gets N steps: the time limit applies only when asked for (or when
  // nothing else would end the walk).  The stall and fall guards still end a walk that stops.
  s.max_time = o.seconds.value_or(s.max_steps > 0 ? 0.0 : 60.0);
  s.sample_interval = o.out.empty() ? 0.0 : o.sample_interval;
  const auto t0 = std::chrono::steady_clock::now();
  const Simulated sim = simulate(o, s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The ODE walker's summary, with the walker and the model as the chosen model knows them.
  nlohmann::json summary = pdw::io::simulation_summary(sim.result, o.walker.file, pdw::Walker{}, s, wall);
  summary["walker"] = sim.walker;
  summary["model"] = sim.model_settings;
  if (o.out.empty()) {
    std::cout << summary.dump(2) << "\n";
    return;
  }
  namespace file = pdw::io::schema::file;
  pdw::io::write_simulation(o.out, sim.result, summary);
  std::cout << "pdw simulate: " << pdw::io::simulation_line(sim.result) << "; wrote "
            << (std::filesystem::path(o.out) / file::summary_json).string() << ", " << file::trajectory_csv << ", "
            << file::events_csv << "\n";
}

void add(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::number_setting, pdw::app::integer_setting;
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("simulate", "Simulate a walker file from its initial condition to an outcome");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON), e.g. assets/walkers/paper-table1.json")
      ->required()->check(CLI::ExistingFile);
  add_setting_flag(*cmd, "--steps", o->sim.max_steps, integer_setting(0, 10000000, "steps", "Stop after this many heel strikes (0 = no step limit)"));
  add_setting_flag(*cmd, "--seconds", o->seconds,
                   number_setting(0, 1e7, "time units", "Stop after this much simulated time (0 = no limit; default 60, no limit when --steps is given)"));
  pdw::app::add_sim_flags(*cmd, o->sim, pdw::app::dt_flag | pdw::app::coulomb_friction_flag | pdw::app::no_impact_steps_flag | pdw::app::plain_stepping_flag);
  cmd->add_option("--out", o->out, "Write summary.json, trajectory.csv and events.csv into this folder (without it the summary is printed)");
  add_setting_flag(*cmd, "--sample-interval", o->sample_interval, number_setting(1e-6, 1e6, "time units", "Time between trajectory.csv rows"));
  cmd->add_option("--model", o->model,
                  "ode: the ODE walker (default); kneed: the exact planar model (--dt and --plain-stepping do "
                  "not apply; it also takes walker files that describe a general mechanism)")
      ->check(CLI::IsMember({"ode", "kneed"}))
      ->capture_default_str();
  cmd->callback([o] {
    if (o->sim.max_steps == 0 && o->seconds == 0.0)
      throw pdw::app::CommandFailed("pdw simulate: give --steps or --seconds a positive value, or the run never ends", 2);
    run(*o);
  });
}

const pdw::app::CommandRegistration reg{"simulate", 10, add};

}  // namespace
