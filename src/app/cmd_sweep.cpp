// `pdw sweep`: bifurcation diagrams in the slope.  Continues the period-1 orbit, locates its flips
// and folds, follows the period-doubled branches, walks the brute-force diagram, and writes
// sweep.json, sweep.csv and the figures.  All analysis is analysis::sweep_slopes; this file only
// chooses the model, parses the options and reports.
//   pdw sweep --model simplest --slopes A:B:STEP [--out DIR]
//   pdw sweep WALKER.json --slopes A:B:STEP [--model kneed|ode] [--out DIR]
#include <cmath>
#include <optional>
#include <sstream>

#include "analysis/periodicity.hpp"
#include "analysis/simplest_walker.hpp"
#include "analysis/sweep.hpp"
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "evolve/sweep_models.hpp"
#include "io/gait_files.hpp"
#include "io/mechanism_file.hpp"
#include "io/output_schema.hpp"
#include "io/slope_range.hpp"
#include "io/sweep_files.hpp"
#include "io/walker_file.hpp"
#include "render/plot/plot_directory.hpp"

namespace {

namespace analysis = pdw::analysis;
using pdw::app::CommandFailed;

struct Options {
  pdw::app::WalkerInput walker;
  std::string model, slopes, out;
  std::optional<double> start_slope;
  pdw::evolve::SweepOverrides overrides;  // the model's numerical defaults the flags replace
  analysis::SweepSettings settings;       // its max_period, follow_branches, brute_force
  pdw::SimSettings sim;
  int walk_steps = 100;
  bool no_plot = false;
};

[[noreturn]] void bad(const std::string& what) { throw CommandFailed("pdw sweep: " + what, 2); }

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A model to sweep, and what sweep.json echoes of it.
struct Model {
  pdw::evolve::SweepModel sweep;
  nlohmann::json source;
};

double choose_start(const Options& o, const std::vector<double>& slopes, double own) {
  const double s = o.start_slope.value_or(own < slopes.front() || own > slopes.back() ? slopes.front() : own);
  if (s < slopes.front() || s > slopes.back())
    bad("--start-slope " + str(s) + " lies outside --slopes [" + str(slopes.front()) + ", " + str(slopes.back()) + "]");
  return s;
}

void check_walker_slopes(const Options& o, const std::vector<double>& slopes) {
  for (double g : slopes)
    if (!(g > -1.5 && g < 1.5)) bad("--slopes '" + o.slopes + "': slope " + str(g) + " out of range, expected |slope| < 1.5 rad");
}

Model simplest_model(const Options& o, const std::vector<double>& slopes) {
  for (double g : slopes)
    if (!(g > 0.0 && g < 0.1)) bad("--slopes '" + o.slopes + "': slope " + str(g) + " out of range for the simplest model, expected 0 < slope < 0.1");
  const double own = std::clamp(pdw::evolve::simplest_own_slope, slopes.front(), slopes.back());
  Model m{pdw::evolve::simplest_sweep_model(choose_start(o, slopes, own), slopes.front()), {}};
  m.source = pdw::io::simplest_sweep_source(m.sweep.start.slope);
  return m;
}

Model ode_model(const Options& o, const std::vector<double>& slopes) {
  check_walker_slopes(o, slopes);
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker.file, o.walker.allow_out_of_range);
  Model m{pdw::evolve::ode_sweep_model(file.walker, o.sim, choose_start(o, slopes, file.walker.slope), slopes.front(), o.walk_steps), {}};
  m.source = pdw::io::walker_sweep_source(pdw::io::walker_gait_source(o.walker.file, file.walker, o.sim), m.sweep.start.slope,
                                          o.walk_steps, "finite_differences");
  return m;
}

Model kneed_model(const Options& o, const std::vector<double>& slopes) {
  check_walker_slopes(o, slopes);
  if (o.overrides.fd_step) bad("--fd-step: the exact model's Jacobian is exact, no finite differences to set");
  const pdw::io::KneedWalkerFile file = pdw::io::load_kneed_walker_file(o.walker.file, o.walker.allow_out_of_range);
  const pdw::evolve::KneedWalker walker = pdw::io::kneed_walker(file);
  Model m{pdw::evolve::kneed_sweep_model(walker, choose_start(o, slopes, file.mechanism.slope), slopes.front(), o.walk_steps), {}};
  m.sweep.warnings.insert(m.sweep.warnings.begin(), file.warnings.begin(), file.warnings.end());
  m.source = pdw::io::walker_sweep_source(pdw::io::kneed_gait_source(o.walker.file, file, walker.settings), m.sweep.start.slope,
                                          o.walk_steps, "exact");
  return m;
}

void plot(const std::string& out) {
  try {
    const pdw::plot::PlotResult p = pdw::plot::plot_directory(out);
    for (const auto& d : p.drawn) std::cerr << "pdw sweep: drew " << (p.figures_dir / d.name).string() << ".{png,svg,gp,dat}\n";
    pdw::app::print_warnings("pdw sweep", p.warnings);
    for (const auto& f : p.failures) std::cerr << "pdw sweep: figure failed: " << f << "\n";
  } catch (const pdw::plot::GnuplotMissing& e) {
    std::cerr << "pdw sweep: no figures: " << e.what() << " (run `pdw plot " << out << "` later)\n";
  }
}

void run(const Options& o) {
  pdw::io::SlopeRange range;
  try {
    range = pdw::io::parse_slope_range(o.slopes);
  } catch (const pdw::io::SlopeRangeError& e) {
    bad(std::string("--slopes ") + e.what());
  }
  // The flags' Settings checked each range (app/flags.hpp).  Period k shows in
  // max(tail_steps, 2k) k-step comparisons: fewer kept steps than period 1 needs would call every
  // gait "not settled".
  const int fewest = analysis::tail_comparisons(1, analysis::AnalysisSettings{}) + 1;
  if (o.overrides.kept && *o.overrides.kept < fewest)
    bad("--steps " + std::to_string(*o.overrides.kept) + ": too few to tell a period, expected >= " + std::to_string(fewest) +
        " (period k needs max(" + std::to_string(fewest - 1) + ", 2k) + k)");
  analysis::SweepSettings settings = o.settings;
  // Continuation steps no longer in slope than the grid, so the branches are as fine as the diagram.
  const double span = range.slopes.back() - range.slopes.front();
  settings.continuation.max_slope_step = range.step > 0 ? range.step : std::max(span, 1e-4);
  Model m;
  try {
    if (!o.walker.file.empty()) {
      if (o.model == "simplest") bad("give a WALKER.json or --model simplest, not both");
      m = o.model == "kneed" ? kneed_model(o, range.slopes) : ode_model(o, range.slopes);
    } else if (o.model == "simplest") {
      m = simplest_model(o, range.slopes);
    } else if (!o.model.empty()) {
      bad("--model " + o.model + " sweeps a walker: give its WALKER.json");
    } else {
      bad("give a WALKER.json or --model simplest (got --model '" + o.model + "')");
    }
  } catch (const analysis::NoOrbitAtStart& e) {
    throw CommandFailed(std::string("pdw sweep: ") + e.what(), 1);
  }
  pdw::evolve::configure_sweep(m.sweep, o.overrides, settings);
  std::cerr << "pdw sweep: " << range.slopes.size() << " slopes " << range.slopes.front() << " .. "
            << range.slopes.back() << ", period-1 orbit from slope " << m.sweep.start.slope << "\n";
  analysis::SweepResult result;
  try {
    result = analysis::sweep_slopes(m.sweep.family, range.slopes, m.sweep.start, settings);
  } catch (const analysis::NoOrbitAtStart& e) {
    throw CommandFailed(std::string("pdw sweep: ") + e.what(), 1);
  }
  pdw::app::print_warnings("pdw sweep", m.sweep.warnings);
  std::cerr << pdw::io::sweep_report(result);
  const pdw::io::SweepContext context{m.source, pdw::io::slopes_json(range), m.sweep.coordinates, m.sweep.warnings};
  if (o.out.empty()) {
    std::cout << pdw::io::sweep_json(result, settings, context).dump(1) << "\n";
    return;
  }
  pdw::io::write_sweep_files(o.out, result, settings, context);
  std::cerr << "pdw sweep: wrote " << o.out << "/" << pdw::io::schema::file::sweep_json << ", " << o.out << "/"
            << pdw::io::schema::file::sweep_csv << "\n";
  if (!o.no_plot) plot(o.out);
}

void add(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("sweep", "Bifurcation diagram in the slope: continued orbits, flips, folds, brute force");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON) to sweep");
  cmd->add_option("--model", o->model,
                  "simplest: the simplest walking model; with a walker file: ode (the ODE walker, default) or kneed "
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
  cmd->add_flag("--no-plot", o->no_plot, "Write sweep.json and sweep.csv but no figures");
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration registration{"sweep", 55, add};

}  // namespace
