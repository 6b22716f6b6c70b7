// `pdw basin WALKER.json --theta A:B:STEP --push A:B:STEP [--model kneed|ode] [--out DIR]`: from
// which initial leg angle and push the walk converges onto the walker's own orbit.  The work is
// commands::basin; this file defines the flags and reports (basin.csv, basin.json).
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/basin.hpp"
#include "models/registry.hpp"

namespace {

void run_basin(const pdw::commands::BasinRequest& request) {
  const auto b = pdw::commands::basin(request, pdw::app::note_printer("pdw basin"));
  if (!b.written.empty())
    std::cerr << "pdw basin: wrote " << b.written[0].string() << ", " << b.written[1].filename().string() << "\n";
  std::cout << "pdw basin: " << request.walker.file << " (" << b.model << "): " << b.summary << "\n";
}

void add_basin(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::integer_setting;
  auto o = std::make_shared<pdw::commands::BasinRequest>();
  auto* cmd = app.add_subcommand("basin", "From which initial theta and push a walker's walk converges onto its own orbit");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON, with genes)")->required();
  cmd->add_option("--theta", o->theta, "Initial leg angles A:B:STEP (rad), as --slopes of pdw sweep")->required();
  cmd->add_option("--push", o->push, "Initial pushes A:B:STEP (rad per time unit)")->required();
  cmd->add_option("--model", o->model, "kneed (the exact model, default) or ode (the ODE walker)")->check(CLI::IsMember({"kneed", "ode"}));
  cmd->footer("Models: gene walkers only (the grid is over the theta gene and the initial push), in the exact model "
              "(mechanism) or the ODE walker (ode_walker); a file of another model (" + pdw::models::models_help() +
              ") is refused, saying so.");
  add_setting_flag(*cmd, "--steps", o->settings.steps, integer_setting(1, 100000, "steps", "Strides walked from each start"));
  add_setting_flag(*cmd, "--tolerance", o->settings.tolerance,
                   pdw::app::number_setting(1e-15, 1, "section units", "Distance to the orbit that counts as converged"));
  pdw::app::add_sim_flags(*cmd, o->settings.sim, pdw::app::dt_flag | pdw::app::coulomb_friction_flag);
  add_setting_flag(*cmd, "--threads", o->settings.threads, pdw::app::field_setting("ga.threads", "Threads (0 = all cores)"));
  cmd->add_option("--out", o->out, "Folder for basin.csv and basin.json");
  cmd->callback([o] { run_basin(*o); });
}

const pdw::app::CommandRegistration basin_registration{"basin", 57, add_basin};

}  // namespace
