// `pdw crosscheck WALKER.json... [--dts 0.001,0.0005,0.00025] [--out DIR]`: the ODE walker against
// the exact model of the same walker; the work is commands::crosscheck, this file defines the flags
// and prints the table.
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/crosscheck.hpp"

namespace {

void run_crosscheck(const pdw::commands::CrosscheckRequest& request) {
  const auto c = pdw::commands::crosscheck(request, pdw::app::note_printer("pdw crosscheck"));
  std::cout << c.table;
  if (!c.written.empty()) std::cerr << "pdw crosscheck: wrote " << pdw::app::file_list(c.written) << "\n";
}

void add_crosscheck(CLI::App& app) {
  auto o = std::make_shared<pdw::commands::CrosscheckRequest>();
  auto* cmd = app.add_subcommand(
      "crosscheck", "The ODE walker against the exact model: first step, one stride and limit cycle at several dt, with the order");
  cmd->add_option("walkers", o->walkers, "Gene walker files (JSON)")->required()->check(CLI::ExistingFile);
  pdw::app::add_allow_out_of_range(*cmd, o->allow_out_of_range);
  cmd->add_option("--dts", o->settings.dts, "The ODE walker's time steps, comma-separated (largest first for the orders)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for crosscheck.json and crosscheck.csv (default: the table only)");
  pdw::app::add_setting_flag(*cmd, "--steps", o->settings.exact_steps,
                             pdw::app::integer_setting(2, 10000000, "steps", "The exact model's free walk that finds its orbit"));
  pdw::app::add_sim_flags(*cmd, o->settings.sim, pdw::app::coulomb_friction_flag);
  cmd->callback([o] { run_crosscheck(*o); });
}

const pdw::app::CommandRegistration crosscheck_registration{"crosscheck", 52, add_crosscheck};

}  // namespace
