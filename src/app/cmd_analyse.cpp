// `pdw analyse`: a walk in, its gait out (gait.json, return_map.csv); the work is
// commands::analyse.  This file defines the flags and prints the result.
//   pdw analyse --model simplest --slope G [--steps N] [--out DIR] [--assert-periodic]
//   pdw analyse WALKER.json [--steps N] [--out DIR] [--assert-periodic]   (the file's own model)
//   pdw analyse GENE_WALKER.json --model kneed [...]   (a gene walker in the exact model, exact Jacobian)
//   pdw analyse --data FILE | --trajectory FILE [--event E]   (users' data: app/analyse_data_flags.hpp)
#include "app/analyse_data_flags.hpp"
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/analyse.hpp"
#include "models/registry.hpp"

namespace {

using pdw::app::CommandFailed;

void run_analyse(const pdw::commands::AnalyseRequest& request, bool assert_periodic) {
  const auto a = pdw::commands::analyse(request, pdw::app::note_printer("pdw analyse"));
  std::cerr << a.roughness_table;
  if (request.out.empty()) std::cout << a.gait.dump(2) << "\n";
  else std::cerr << "pdw analyse: wrote " << pdw::app::file_list(a.written) << "\n";
  if (!assert_periodic) return;
  if (!a.verdict.periodic_and_stable()) throw CommandFailed("not periodic and stable: " + a.verdict.explanation(), 1);
  std::cerr << "pdw analyse: periodic and stable: " << a.verdict.explanation() << "\n";
}

void add_analyse(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::number_setting, pdw::app::integer_setting;
  auto o = std::make_shared<pdw::commands::AnalyseRequest>();
  auto assert_periodic = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("analyse", "Analyse a gait: period, transient, return maps, Floquet multipliers");
  cmd->footer("Models (the walker file's 'model', or what its content implies): " + pdw::models::models_help());
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON) to simulate and analyse, by its own model");
  cmd->add_option("--model", o->model,
                  "With a gene walker file: ode (the ODE walker, default) or kneed (the exact planar model, exact "
                  "Jacobian); without a file: simplest (the reference model)")
      ->check(CLI::IsMember({"simplest", "ode", "kneed"}));
  add_setting_flag(*cmd, "--slope", o->slope, number_setting(0, 0.1, "rad", "Slope gamma of the simplest walking model, 0 < G < 0.1"));
  add_setting_flag(*cmd, "--steps", o->steps, integer_setting(1, 10000000, "steps", "Steps to simulate"));
  cmd->add_option("--gait", o->gait, "Period-1 gait to start near (simplest model)")->check(CLI::IsMember({"long", "short"}))->capture_default_str();
  add_setting_flag(*cmd, "--perturb", o->perturbation, number_setting(-1, 1, "", "Relative perturbation of the start's theta' (simplest model)"));
  add_setting_flag(*cmd, "--fd-step", o->overrides.fd_step,
                   number_setting(1e-12, 1, "section units", "Finite-difference step of the Jacobian (default 1e-6; 1e-5 for a walker file in ODE)"));
  add_setting_flag(*cmd, "--newton-tolerance", o->overrides.newton_tolerance,
                   number_setting(1e-15, 1, "section units", "Newton convergence |P(x) - x| (default 1e-11; 1e-9 for a walker file in ODE)"));
  add_setting_flag(*cmd, "--tolerance", o->overrides.tolerance, number_setting(1e-15, 1, "section units", "Periodicity and transient tolerance (default 1e-6)"));
  cmd->add_option("--out", o->out, "Folder for gait.json and return_map.csv (default: gait.json to stdout)");
  pdw::app::add_sim_flags(*cmd, o->sim, pdw::app::dt_flag | pdw::app::coulomb_friction_flag | pdw::app::no_impact_steps_flag);
  cmd->add_flag("--assert-periodic", *assert_periodic, "Exit 1 unless the gait is periodic and stable");
  cmd->add_flag("--roughness", o->roughness,
                "Probe the stride map's smoothness: |P(x + h e_i) - P(x)| / h for h from 1e-7 to 1e-2, into gait.json and a table on stderr");
  cmd->add_flag("--full-state", o->full_state,
                "ODE walker: analyse the full planar state (8 coordinates, the stance knee too) instead of the 6-coordinate section");
  auto data = std::make_shared<pdw::commands::AnalyseDataRequest>();
  pdw::app::add_analyse_data_flags(*cmd, *data);
  cmd->callback([o, data, assert_periodic] {
    if (pdw::app::wants_data(*data) && !o->walker.file.empty())
      throw CommandFailed("pdw analyse: --data / --trajectory take no WALKER.json (got '" + o->walker.file + "')", 2);
    if (pdw::app::wants_data(*data)) return pdw::app::run_analyse_data(*data, o->overrides.tolerance, o->out, *assert_periodic);
    run_analyse(*o, *assert_periodic);
  });
}

const pdw::app::CommandRegistration analyse_registration{"analyse", 50, add_analyse};

}  // namespace
