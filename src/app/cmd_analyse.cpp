// `pdw analyse`: a walk in, its gait out (gait.json, return_map.csv): period, transient, fixed
// point, Floquet multipliers, verdict.  All analysis is analysis::analyse_gait and the walks are
// evolve/gait_walks.hpp; this file only chooses the walk and writes the report.
//   pdw analyse --model simplest --slope G [--steps N] [--out DIR] [--assert-periodic]
//   pdw analyse WALKER.json [--steps N] [--out DIR] [--assert-periodic]   (the ODE walker)
//   pdw analyse WALKER.json --model kneed [...]   (the exact model, exact Jacobian)
#include "analysis/verdict.hpp"
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "evolve/gait_walks.hpp"
#include "evolve/walker_analysis.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"

namespace {

namespace analysis = pdw::analysis;
namespace evolve = pdw::evolve;
using pdw::app::CommandFailed;

struct Options {
  pdw::app::WalkerInput walker;
  std::string model, gait = "long", out;
  double slope = 0.009, perturbation = 1e-3;
  int steps = 80;
  evolve::AnalysisOverrides overrides;
  pdw::SimSettings sim;
  bool assert_periodic = false, roughness = false, full_state = false;
};

// A walk and its stride maps, and what gait.json echoes of its source.
struct Walk {
  evolve::GaitWalk walk;
  nlohmann::json source;
};

Walk simplest_walk(const Options& o) {
  if (o.slope == 0.0 || o.slope == 0.1)  // the flag's Setting checked [0, 0.1]
    throw CommandFailed("--slope = " + evolve::setting_text(o.slope) + ": expected 0 < G < 0.1 (rad)", 2);
  const analysis::SimplestWalker model{.slope = o.slope};
  auto walk = evolve::simplest_gait_walk(
      model, o.gait == "short" ? analysis::SimplestGait::short_period : analysis::SimplestGait::long_period, o.perturbation, o.steps);
  nlohmann::json source = pdw::io::simplest_gait_source(model, o.gait, walk.period_one_gait, o.perturbation);
  return {std::move(walk), std::move(source)};
}

Walk walker_walk(const Options& o) {
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker.file, o.walker.allow_out_of_range);
  evolve::WalkerGaitWalk walk = evolve::ode_gait_walk(file.walker, o.sim, o.steps, o.full_state);
  if (walk.because == evolve::CoordinatesBecause::knee_released)
    std::cerr << "pdw analyse: the heel strikes release the stance knee: analysing the full state (8 coordinates)\n";
  nlohmann::json source = pdw::io::walker_gait_source(o.walker.file, file.walker, o.sim);
  source["coordinates"] = walk.coordinates == evolve::WalkerCoordinates::section ? "section" : "full_state";
  source["coordinates_because"] = evolve::to_string(walk.because);
  return {std::move(walk), std::move(source)};
}

Walk kneed_walk(const Options& o) {
  const pdw::io::KneedWalkerFile file = pdw::io::load_kneed_walker_file(o.walker.file, o.walker.allow_out_of_range);
  pdw::app::print_warnings("pdw analyse", file.warnings);
  const evolve::KneedWalker walker = pdw::io::kneed_walker(file);
  return {evolve::kneed_gait_walk(walker, o.steps), pdw::io::kneed_gait_source(o.walker.file, file, walker.settings)};
}

void run(const Options& o) {
  Walk walk;
  if (!o.walker.file.empty()) {
    if (o.model == "simplest") throw CommandFailed("pdw analyse: --model simplest takes no WALKER.json (give --model ode or kneed with one)", 2);
    walk = o.model == "kneed" ? kneed_walk(o) : walker_walk(o);
  } else if (o.model == "simplest") {
    walk = simplest_walk(o);
  } else {
    throw CommandFailed("pdw analyse: give a WALKER.json or --model simplest (got --model '" + o.model + "')", 2);
  }
  // The ODE walker's defaults are looser than the reference model's (evolve/walker_analysis.hpp); the
  // exact model's strides are as clean as the reference model's and take its defaults.
  const bool ode = !o.walker.file.empty() && o.model != "kneed";
  analysis::AnalysisSettings settings =
      evolve::with_overrides(ode ? evolve::walker_analysis_settings() : analysis::AnalysisSettings{}, o.overrides);
  settings.probe_roughness = o.roughness;
  const analysis::GaitAnalysis report =
      analysis::analyse_gait(walk.walk.series, &walk.walk.map, settings, walk.walk.exact ? &*walk.walk.exact : nullptr);
  if (report.roughness) std::cerr << pdw::io::roughness_table(*report.roughness, walk.walk.series.coordinates);
  namespace file = pdw::io::schema::file;
  if (o.out.empty()) {
    std::cout << pdw::io::gait_json(report, walk.source).dump(2) << "\n";
  } else {
    pdw::io::write_gait_files(o.out, report, walk.source);
    std::cerr << "pdw analyse: wrote " << o.out << "/" << file::gait_json << ", " << o.out << "/" << file::return_map_csv << "\n";
  }
  if (o.assert_periodic) {
    const analysis::PeriodicityVerdict v = analysis::judge(report);
    if (!v.periodic_and_stable()) throw CommandFailed("not periodic and stable: " + v.explanation(), 1);
    std::cerr << "pdw analyse: periodic and stable: " << v.explanation() << "\n";
  }
}

void add(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::number_setting, pdw::app::integer_setting;
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("analyse", "Analyse a gait: period, transient, return maps, Floquet multipliers");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON) to simulate and analyse");
  cmd->add_option("--model", o->model,
                  "With a walker file: ode (the ODE walker, default) or kneed (the exact planar model, exact "
                  "Jacobian); without one: simplest (the reference model)")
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
  cmd->add_flag("--assert-periodic", o->assert_periodic, "Exit 1 unless the gait is periodic and stable");
  cmd->add_flag("--roughness", o->roughness,
                "Probe the stride map's smoothness: |P(x + h e_i) - P(x)| / h for h from 1e-7 to 1e-2, into gait.json and a table on stderr");
  cmd->add_flag("--full-state", o->full_state,
                "ODE walker: analyse the full planar state (8 coordinates, the stance knee too) instead of the 6-coordinate section");
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration registration{"analyse", 50, add};

}  // namespace
