// `pdw basin WALKER.json --theta A:B:STEP --push A:B:STEP [--model kneed|ode] [--out DIR]`: from
// which initial leg angle and push the walk converges onto the walker's own orbit.  All of it is
// evolve::measure_basin; this file parses, calls and reports (basin.csv, basin.json).
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/setting_flags.hpp"
#include "evolve/basin.hpp"
#include "io/atomic_file.hpp"
#include "io/basin_files.hpp"
#include "io/slope_range.hpp"
#include "io/walker_file.hpp"

namespace {

using pdw::app::CommandFailed;

struct Options {
  std::string walker_file, theta, push, out;
  std::string model = "kneed";
  int steps = 150;
  double tolerance = 1e-6;
  double dt = 0.001;
  int threads = 1;
  bool allow_out_of_range = false;
};

std::vector<double> grid(const std::string& flag, const std::string& text) {
  try {
    return pdw::io::parse_slope_range(text, 10000).slopes;
  } catch (const pdw::io::SlopeRangeError& e) {
    throw CommandFailed("pdw basin: " + flag + " " + e.what(), 2);
  }
}

void run(const Options& o) {
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker_file, o.allow_out_of_range);
  pdw::evolve::BasinSettings s;
  s.model = o.model == "ode" ? pdw::evolve::BasinModel::ode : pdw::evolve::BasinModel::exact;
  s.thetas = grid("--theta", o.theta);
  s.pushes = grid("--push", o.push);
  s.steps = o.steps;
  s.tolerance = o.tolerance;
  s.sim.dt = o.dt;
  s.threads = static_cast<std::size_t>(o.threads);
  pdw::evolve::Basin b;
  try {
    b = pdw::evolve::measure_basin(file.walker, s);
  } catch (const std::runtime_error& e) {
    throw CommandFailed("pdw basin: " + o.walker_file + ": " + e.what(), 1);
  }
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    const std::filesystem::path dir(o.out);
    pdw::io::write_file_atomically(dir / "basin.csv", pdw::io::basin_csv(b));
    const nlohmann::json source = {{"walker_file", o.walker_file}, {"theta", o.theta}, {"push", o.push}, {"dt", o.dt}};
    pdw::io::write_file_atomically(dir / "basin.json", pdw::io::basin_json(b, s, source).dump(2) + "\n");
    std::cerr << "pdw basin: wrote " << o.out << "/basin.csv, basin.json\n";
  }
  std::cout << "pdw basin: " << o.walker_file << " (" << o.model << "): " << pdw::io::basin_summary(b) << "\n";
}

void add(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("basin", "From which initial theta and push a walker's walk converges onto its own orbit");
  cmd->add_option("walker", o->walker_file, "Walker file (JSON, with genes)")->required();
  cmd->add_option("--theta", o->theta, "Initial leg angles A:B:STEP (rad), as --slopes of pdw sweep")->required();
  cmd->add_option("--push", o->push, "Initial pushes A:B:STEP (rad per time unit)")->required();
  cmd->add_option("--model", o->model, "kneed (the exact model, default) or ode")->check(CLI::IsMember({"kneed", "ode"}));
  pdw::app::add_setting_flag(*cmd, "--steps", o->steps, pdw::app::integer_setting(1, 100000, "steps", "Strides walked from each start"));
  pdw::app::add_setting_flag(*cmd, "--tolerance", o->tolerance,
                             pdw::app::number_setting(1e-15, 1, "section units", "Distance to the orbit that counts as converged"));
  pdw::app::add_setting_flag(*cmd, "--dt", o->dt, pdw::app::field_setting("sim.dt", "Integration step of the ODE walker"));
  pdw::app::add_setting_flag(*cmd, "--threads", o->threads, pdw::app::integer_setting(0, 1024, "", "Threads (0 = all cores)"));
  cmd->add_option("--out", o->out, "Folder for basin.csv and basin.json");
  cmd->add_flag("--allow-out-of-range", o->allow_out_of_range, "Accept genes outside the paper's ranges");
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration registration{"basin", 57, add};

}  // namespace
