// `pdw measure WALKER.json [--height H] [--sigma S] [--box W] [--out DIR]`: the gait sensitivity
// norm, the mean first-passage time on a random slope and the basin size, for any model.  The
// work is commands::measure; this file defines the flags and prints the result.
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/measure.hpp"
#include "models/registry.hpp"

namespace {

void run_measure(const pdw::commands::MeasureRequest& request) {
  const auto r = pdw::commands::measure(request, pdw::app::note_printer("pdw measure"));
  if (!r.written.empty()) std::cerr << "pdw measure: wrote " << r.written.string() << "\n";
  std::cout << "pdw measure: " << request.walker.file << " (" << r.model << ")\n";
  for (const std::string& line : r.summary) std::cout << "  " << line << "\n";
}

void add_measure(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::integer_setting, pdw::app::number_setting;
  auto o = std::make_shared<pdw::commands::MeasureRequest>();
  auto* cmd = app.add_subcommand("measure", "Gait sensitivity norm, mean first-passage time on a random slope, basin size (docs/measures.md)");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON), by its own model")->required();
  cmd->add_option("--model", o->model, "With a gene walker file: kneed (the exact model, default) or ode (the ODE walker: slow)")
      ->check(CLI::IsMember({"kneed", "ode"}));
  cmd->footer("Models: " + pdw::models::models_help() + ".");
  add_setting_flag(*cmd, "--walk-steps", o->walk_steps, integer_setting(1, 100000, "steps", "Steps walked from the start to find the orbit"));
  add_setting_flag(*cmd, "--height", o->height, number_setting(1e-9, 1, "length", "Step-down height of the gait sensitivity norm"));
  add_setting_flag(*cmd, "--second-height", o->second_height,
                   number_setting(0, 1, "length", "The second, smaller step-down (0: a quarter of --height): the norm must agree at both (it is linearised)"));
  add_setting_flag(*cmd, "--gsn-steps", o->gsn.max_steps, integer_setting(1, 1000000, "steps", "Steps followed for the response to decay"));
  add_setting_flag(*cmd, "--sigma", o->sigma, number_setting(1e-9, 1, "rad", "Standard deviation of the slope drawn each step"));
  add_setting_flag(*cmd, "--walks", o->monte_carlo.walks, integer_setting(1, 10000000, "walks", "Monte Carlo walks"));
  add_setting_flag(*cmd, "--mc-steps", o->monte_carlo.max_steps, integer_setting(1, 100000000, "steps", "Steps per Monte Carlo walk at most"));
  add_setting_flag(*cmd, "--seed", o->monte_carlo.seed, integer_setting(0, 4000000000, "", "Seed of the Monte Carlo slopes and the basin's box"));
  add_setting_flag(*cmd, "--mesh-resolution", o->mesh_resolution,
                   integer_setting(1, 100000, "cells", "Markov chain: cells across the walks' range, per section coordinate"));
  add_setting_flag(*cmd, "--mesh-cells", o->chain.max_cells, integer_setting(1, 100000000, "cells", "Markov chain: the most cells"));
  add_setting_flag(*cmd, "--slope-bins", o->chain.slope_bins, integer_setting(1, 10000, "bins", "Markov chain: bins of the slope distribution"));
  add_setting_flag(*cmd, "--max-memory", o->chain.max_memory_mb, number_setting(1, 1e6, "MB", "Markov chain: refuse a mesh estimated above this"));
  add_setting_flag(*cmd, "--box", o->basin.half_width, number_setting(1e-12, 100, "section units", "Basin: half-width of the box of section states"));
  add_setting_flag(*cmd, "--box-samples", o->basin.samples, integer_setting(1, 10000000, "states", "Basin: states drawn in the box"));
  add_setting_flag(*cmd, "--box-steps", o->basin.max_steps, integer_setting(1, 1000000, "steps", "Basin: steps walked from each"));
  cmd->add_option("--out", o->out, "Folder for measures.json");
  cmd->callback([o] {
    o->basin.seed = o->monte_carlo.seed;
    run_measure(*o);
  });
}

const pdw::app::CommandRegistration measure_registration{"measure", 58, add_measure};

}  // namespace
