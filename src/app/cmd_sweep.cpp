// `pdw sweep`: bifurcation diagrams in the slope (sweep.json, sweep.csv and the figures); the work
// is commands::sweep.  This file defines the flags, prints the result and draws the figures.
//   pdw sweep --model simplest --slopes A:B:STEP [--out DIR]
//   pdw sweep WALKER.json --slopes A:B:STEP [--model kneed|ode] [--out DIR]   (the file's own model)
#include "app/command_registry.hpp"
#include "app/field_flags.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/sweep.hpp"
#include "commands/plot.hpp"
#include "models/registry.hpp"

namespace {

void plot_sweep(const std::string& out) {
  try {
    const pdw::plot::PlotResult p = pdw::commands::plot_outputs({out});
    for (const auto& d : p.drawn) std::cerr << "pdw sweep: drew " << (p.figures_dir / d.name).string() << ".{png,svg,gp,dat}\n";
    pdw::app::print_warnings("pdw sweep", p.warnings);
    for (const auto& f : p.failures) std::cerr << "pdw sweep: figure failed: " << f << "\n";
  } catch (const pdw::plot::GnuplotMissing& e) {
    std::cerr << "pdw sweep: no figures: " << e.what() << " (run `pdw plot " << out << "` later)\n";
  }
}

void run_sweep(const pdw::commands::SweepRequest& request, bool no_plot) {
  const auto s = pdw::commands::sweep(request, pdw::app::note_printer("pdw sweep"));
  pdw::app::print_warnings("pdw sweep", s.warnings);
  std::cerr << s.report;
  if (request.out.empty()) {
    std::cout << s.sweep.dump(1) << "\n";
    return;
  }
  std::cerr << "pdw sweep: wrote " << pdw::app::file_list(s.written) << "\n";
  if (!no_plot) plot_sweep(request.out);
}

void add_sweep(CLI::App& app) {
  auto o = std::make_shared<pdw::commands::SweepRequest>();
  auto no_plot = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("sweep", "Bifurcation diagram in the slope: continued orbits, flips, folds, brute force");
  cmd->footer("Models (the walker file's 'model', or what its content implies): " + pdw::models::models_help());
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON) to sweep, by its own model");
  cmd->add_option("--model", o->model,
                  "simplest: the simplest walking model; with a gene walker file: ode (the ODE walker, default) or kneed "
                  "(the exact planar model, exact Jacobians)")
      ->check(CLI::IsMember({"simplest", "ode", "kneed"}));
  cmd->add_option("--slopes", o->slopes, "Slopes: A:B:STEP, A:B:nN (N evenly spaced), G, or G1,G2,... [rad]")->required();
  cmd->add_option("--out", o->out, "Folder for sweep.json, sweep.csv and figures/ (default: sweep.json to stdout)");
  using pdw::app::add_setting_flag, pdw::app::integer_setting, pdw::app::number_setting;
  add_setting_flag(*cmd, "--start-slope", o->start_slope,
                   number_setting(-1.5, 1.5, "rad", "Slope where the period-1 orbit is first solved for (default: the walker's own, 0.009 for simplest, else the first)"));
  add_setting_flag(*cmd, "--transient", o->overrides.transient,
                   integer_setting(0, 10000000, "steps", "Brute force: steps dropped at each slope (default 250; ode 60, kneed 200)"));
  add_setting_flag(*cmd, "--steps", o->overrides.kept,
                   integer_setting(1, 10000000, "steps", "Brute force: sections kept at each slope, >= 9 (default 48; ode 24)"));
  pdw::app::flag_sets_field(*cmd, "--steps", "kept");
  add_setting_flag(*cmd, "--max-period", o->settings.max_period, integer_setting(1, 64, "steps", "Follow period-doubled branches up to this period"));
  add_setting_flag(*cmd, "--tolerance", o->overrides.periodicity_tolerance,
                   number_setting(1e-15, 1, "section units", "Brute force: periodicity tolerance (default 1e-8; ode 1e-4)"));
  add_setting_flag(*cmd, "--fd-step", o->overrides.fd_step,
                   number_setting(1e-12, 1, "section units", "Finite-difference step of the Jacobian (default 1e-6; ode 1e-3; kneed: none, exact)"));
  add_setting_flag(*cmd, "--newton-tolerance", o->overrides.newton_tolerance,
                   number_setting(1e-15, 1, "section units", "Corrector convergence |P^k(x) - x| (default 1e-11; ode 1e-4, kneed 1e-10)"));
  pdw::app::add_sim_flags(*cmd, o->sim, pdw::app::dt_flag);
  add_setting_flag(*cmd, "--walk-steps", o->walk_steps,
                   integer_setting(1, 10000000, "steps", "Walker file: steps of the free walk whose last section starts Newton"));
  cmd->add_flag_callback("--no-branches", [o] { o->settings.follow_branches = false; }, "Skip the continuation (brute force only)");
  cmd->add_flag_callback("--no-brute-force", [o] { o->settings.brute_force = false; }, "Skip the brute-force diagram (continuation only)");
  cmd->add_flag("--no-plot", *no_plot, "Write sweep.json and sweep.csv but no figures");
  cmd->callback([o, no_plot] { run_sweep(*o, *no_plot); });
}

const pdw::app::CommandRegistration sweep_registration{"sweep", 55, add_sweep};

}  // namespace
