// pdw simulate WALKER.json: one simulation from the walker's initial condition to its outcome.
#include <chrono>
#include <iostream>
#include <optional>

#include "app/command_registry.hpp"
#include "app/setting_flags.hpp"
#include "io/output_schema.hpp"
#include "io/sim_outputs.hpp"
#include "evolve/kneed_walk.hpp"
#include "io/mechanism_file.hpp"
#include "io/walker_file.hpp"

namespace {

struct Options {
  std::string walker;
  std::string out;
  int steps = 0;
  std::optional<double> seconds;  // unset: 60, or no limit when --steps is given
  double dt = 0.001;
  double sample_interval = 0.01;
  bool plain_stepping = false;
  bool no_impact_steps = false;
  double coulomb_friction = pdw::SimSettings{}.coulomb_friction;
  bool allow_out_of_range = false;
  std::string model = "ode";
};

// The walker, simulated by the chosen model, with what the summary echoes of it.
struct Simulated {
  pdw::SimResult result;
  nlohmann::json walker, model_settings;
};

Simulated simulate(const Options& o, const pdw::SimSettings& s) {
  if (o.model == "kneed") {
    const pdw::io::KneedWalkerFile file = pdw::io::load_kneed_walker_file(o.walker, o.allow_out_of_range);
    for (const auto& w : file.warnings) std::cerr << "pdw simulate: warning: " << w << "\n";
    pdw::evolve::KneedWalker walker{file.mechanism, file.start, {}};
    walker.settings.ignore_mid_stance_scuff = file.ignore_mid_stance_scuff;
    nlohmann::json echo = file.genes ? pdw::io::walker_to_json(*file.genes)
                                     : nlohmann::json{{"mechanism", pdw::io::mechanism_to_json(file.mechanism)},
                                                      {"slope", file.mechanism.slope},
                                                      {"gravity", file.mechanism.gravity}};
    const pdw::kneed::Settings& k = walker.settings;
    return {pdw::evolve::simulate_kneed(walker, s), echo,
            {{"model", "kneed"},
             {"absolute_tolerance", k.absolute_tolerance},
             {"relative_tolerance", k.relative_tolerance},
             {"ignore_mid_stance_scuff", k.ignore_mid_stance_scuff}}};
  }
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker, o.allow_out_of_range);
  for (const auto& w : file.warnings) std::cerr << "pdw simulate: warning: " << w << "\n";
  return {pdw::simulate(file.walker, s), pdw::io::walker_to_json(file.walker), {{"model", "ode"}}};
}

void run(const Options& o) {
  pdw::SimSettings s;
  s.dt = o.dt;
  s.max_steps = o.steps;
  // A user asking for N steps gets N steps: the time limit applies only when asked for (or when
  // nothing else would end the walk).  The stall and fall guards still end a walk that stops.
  s.max_time = o.seconds.value_or(o.steps > 0 ? 0.0 : 60.0);
  s.locate_impacts = !o.plain_stepping;
  s.impact_steps = s.persistent_contacts = !o.no_impact_steps;
  s.coulomb_friction = o.coulomb_friction;
  s.sample_interval = o.out.empty() ? 0.0 : o.sample_interval;
  const auto t0 = std::chrono::steady_clock::now();
  const Simulated sim = simulate(o, s);
  const pdw::SimResult& r = sim.result;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The ODE walker's summary, with the walker and the model as the chosen model knows them.
  nlohmann::json summary = pdw::io::simulation_summary(r, o.walker, pdw::Walker{}, s, wall);
  summary["walker"] = sim.walker;
  summary["model"] = sim.model_settings;
  if (o.out.empty()) {
    std::cout << summary.dump(2) << "\n";
    return;
  }
  const std::filesystem::path dir(o.out);
  pdw::io::write_simulation(dir, r, summary);
  namespace file = pdw::io::schema::file;
  std::cout << "pdw simulate: " << pdw::to_string(r.outcome) << " after " << r.steps << " steps, "
            << r.sim_time << " time units (" << r.reason << "); wrote " << (dir / file::summary_json).string()
            << ", " << file::trajectory_csv << ", " << file::events_csv << "\n";
}

void add(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("simulate", "Simulate a walker file from its initial condition to an outcome");
  cmd->add_option("walker", opt->walker, "Walker file (JSON), e.g. assets/walkers/paper-table1.json")
      ->required()->check(CLI::ExistingFile);
  pdw::app::add_setting_flag(*cmd, "--steps", opt->steps,
                             pdw::app::integer_setting(0, 10000000, "steps", "Stop after this many heel strikes (0 = no step limit)"));
  pdw::app::add_setting_flag(*cmd, "--seconds", opt->seconds,
                             pdw::app::number_setting(0, 1e7, "time units", "Stop after this much simulated time (0 = no limit; default 60, no limit when --steps is given)"));
  pdw::app::add_setting_flag(*cmd, "--dt", opt->dt, pdw::app::field_setting("sim.dt", "Integration step"));
  pdw::app::add_setting_flag(*cmd, "--coulomb-friction", opt->coulomb_friction,
                             pdw::app::field_setting("sim.coulomb_friction", "ODE walker: friction of the feet, 0 = unbounded, else Coulomb's mu"));
  cmd->add_option("--out", opt->out, "Write summary.json, trajectory.csv and events.csv into this folder "
                                     "(without it the summary is printed)");
  pdw::app::add_setting_flag(*cmd, "--sample-interval", opt->sample_interval,
                             pdw::app::number_setting(1e-6, 1e6, "time units", "Time between trajectory.csv rows"));
  cmd->add_option("--model", opt->model,
                  "ode: the ODE walker (default); kneed: the exact planar model (--dt and --plain-stepping do "
                  "not apply; it also takes walker files that describe a general mechanism)")
      ->check(CLI::IsMember({"ode", "kneed"}))
      ->capture_default_str();
  cmd->add_flag("--plain-stepping", opt->plain_stepping,
                "Do not locate impacts inside the time step (plain ODE stepping, for comparison)");
  cmd->add_flag("--no-impact-steps", opt->no_impact_steps,
                "Located impacts without their own impulse steps and contacts re-made by ODE each step (the earlier step loop, for comparison)");
  cmd->add_flag("--allow-out-of-range", opt->allow_out_of_range,
                "Accept genes outside the paper's ranges (with a warning)");
  cmd->callback([opt] {
    if (opt->steps == 0 && opt->seconds == 0.0)
      throw pdw::app::CommandFailed("pdw simulate: give --steps or --seconds a positive value, or the run never ends", 2);
    run(*opt);
  });
}

const pdw::app::CommandRegistration reg{"simulate", 10, add};

}  // namespace
