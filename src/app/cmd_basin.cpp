// `pdw basin WALKER.json --theta A:B:STEP --push A:B:STEP [--model kneed|ode] [--out DIR]`: from
// which initial leg angle and push the walk converges onto the walker's own orbit.  All of it is
// evolve::measure_basin; this file parses, calls and reports (basin.csv, basin.json).
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "evolve/basin.hpp"
#include "io/basin_files.hpp"
#include "io/output_schema.hpp"
#include "io/slope_range.hpp"
#include "io/walker_file.hpp"

namespace {

using pdw::app::CommandFailed;

struct Options {
  pdw::app::WalkerInput walker;
  std::string theta, push, out, model = "kneed";
  pdw::evolve::BasinSettings settings;
};

std::vector<double> grid(const std::string& flag, const std::string& text) {
  try {
    return pdw::io::parse_slope_range(text, 10000).slopes;
  } catch (const pdw::io::SlopeRangeError& e) {
    throw CommandFailed("pdw basin: " + flag + " " + e.what(), 2);
  }
}

void run(Options o) {
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker.file, o.walker.allow_out_of_range);
  pdw::evolve::BasinSettings& s = o.settings;
  s.model = o.model == "ode" ? pdw::evolve::BasinModel::ode : pdw::evolve::BasinModel::exact;
  s.thetas = grid("--theta", o.theta);
  s.pushes = grid("--push", o.push);
  pdw::evolve::Basin b;
  try {
    b = pdw::evolve::measure_basin(file.walker, s);
  } catch (const std::runtime_error& e) {
    throw CommandFailed("pdw basin: " + o.walker.file + ": " + e.what(), 1);
  }
  if (!o.out.empty()) {
    namespace file = pdw::io::schema::file;
    pdw::io::write_basin_files(o.out, b, s, {{"walker_file", o.walker.file}, {"theta", o.theta}, {"push", o.push}, {"dt", s.sim.dt}, {"coulomb_friction", s.sim.coulomb_friction}});
    std::cerr << "pdw basin: wrote " << o.out << "/" << file::basin_csv << ", " << file::basin_json << "\n";
  }
  std::cout << "pdw basin: " << o.walker.file << " (" << o.model << "): " << pdw::io::basin_summary(b) << "\n";
}

void add(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::integer_setting;
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("basin", "From which initial theta and push a walker's walk converges onto its own orbit");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON, with genes)")->required();
  cmd->add_option("--theta", o->theta, "Initial leg angles A:B:STEP (rad), as --slopes of pdw sweep")->required();
  cmd->add_option("--push", o->push, "Initial pushes A:B:STEP (rad per time unit)")->required();
  cmd->add_option("--model", o->model, "kneed (the exact model, default) or ode")->check(CLI::IsMember({"kneed", "ode"}));
  add_setting_flag(*cmd, "--steps", o->settings.steps, integer_setting(1, 100000, "steps", "Strides walked from each start"));
  add_setting_flag(*cmd, "--tolerance", o->settings.tolerance,
                   pdw::app::number_setting(1e-15, 1, "section units", "Distance to the orbit that counts as converged"));
  pdw::app::add_sim_flags(*cmd, o->settings.sim, pdw::app::dt_flag | pdw::app::coulomb_friction_flag);
  add_setting_flag(*cmd, "--threads", o->settings.threads, pdw::app::field_setting("ga.threads", "Threads (0 = all cores)"));
  cmd->add_option("--out", o->out, "Folder for basin.csv and basin.json");
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration registration{"basin", 57, add};

}  // namespace
