// pdw simulate WALKER.json: one simulation from the walker's initial condition to its outcome; the
// work is commands::simulate.  This file defines the flags and prints the summary or the files.
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/simulate.hpp"
#include "io/sim_outputs.hpp"
#include "models/registry.hpp"

namespace {

void run_simulate(const pdw::commands::SimulateRequest& request) {
  const auto s = pdw::commands::simulate(request);
  pdw::app::print_warnings("pdw simulate", s.warnings);
  if (request.out.empty()) std::cout << s.summary.dump(2) << "\n";
  else std::cout << "pdw simulate: " << pdw::io::simulation_line(s.walk.outcome, s.walk.steps, s.walk.time, s.walk.reason) << "; wrote " << s.written[0].string() << ", "
                 << s.written[1].filename().string() << ", " << s.written[2].filename().string() << "\n";
}

void add_simulate(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::number_setting, pdw::app::integer_setting;
  auto o = std::make_shared<pdw::commands::SimulateRequest>();
  auto* cmd = app.add_subcommand("simulate", "Simulate a walker file from its initial condition to an outcome, by its own model");
  cmd->footer("Models (the walker file's 'model', or what its content implies): " + pdw::models::models_help());
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON), e.g. assets/walkers/slope0.1-push.json")
      ->required()->check(CLI::ExistingFile);
  add_setting_flag(*cmd, "--steps", o->sim.max_steps, integer_setting(0, 10000000, "steps", "Stop after this many heel strikes (0 = no step limit)"));
  add_setting_flag(*cmd, "--seconds", o->seconds,
                   number_setting(0, 1e7, "time units", "Stop after this much simulated time (0 = no limit; default 60, no limit when --steps is given)"));
  pdw::app::add_sim_flags(*cmd, o->sim, pdw::app::dt_flag | pdw::app::coulomb_friction_flag | pdw::app::no_impact_steps_flag | pdw::app::plain_stepping_flag);
  cmd->add_option("--out", o->out, "Write summary.json, trajectory.csv and events.csv into this folder (without it the summary is printed)");
  add_setting_flag(*cmd, "--sample-interval", o->sample_interval, number_setting(1e-6, 1e6, "time units", "Time between trajectory.csv rows, a whole number of time steps --dt (default: 0.01, or the whole number of steps nearest it)"));
  cmd->add_flag("--section-rows", o->section_rows,
                "trajectory.csv also gets a row just after each heel strike's impact (the model's Poincare section) and, "
                "after its usual columns, heel_strikes (counting those rows) and the section state stance_thigh ... "
                "swing_knee_rate: pdw analyse --trajectory FILE --event \"heel_strikes switches up\" then takes the model's sections");
  cmd->add_option("--model", o->model,
                  "A gene walker's model: ode (the ODE walker, default) or kneed (the exact planar model; --dt and "
                  "--plain-stepping do not apply).  Any other walker file has one model, its own")
      ->check(CLI::IsMember({"ode", "kneed"}));
  cmd->callback([o] { run_simulate(*o); });
}

const pdw::app::CommandRegistration simulate_registration{"simulate", 10, add_simulate};

}  // namespace
