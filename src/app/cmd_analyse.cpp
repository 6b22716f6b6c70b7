// `pdw analyse`: a walk in, its gait out (gait.json, return_map.csv): period, transient, fixed
// point, Floquet multipliers, verdict.  All analysis is analysis::analyse_gait; this file only
// chooses the walk and its stride map and writes the report.
//   pdw analyse --model simplest --slope G [--steps N] [--out DIR] [--assert-periodic]
//   pdw analyse WALKER.json [--steps N] [--out DIR] [--assert-periodic]   (the ODE walker)
//   pdw analyse WALKER.json --model kneed [...]   (the exact model, exact Jacobian)
#include <iostream>
#include <memory>

#include "analysis/simplest_walker.hpp"
#include "evolve/gait_walks.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_stride_map.hpp"
#include "io/mechanism_file.hpp"
#include "io/walker_file.hpp"
#include "analysis/verdict.hpp"
#include <optional>

#include "app/command_registry.hpp"
#include "app/setting_flags.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"

namespace {

namespace analysis = pdw::analysis;

struct Options {
  std::string walker_file;
  std::string model;
  double slope = 0.009;
  int steps = 80;
  std::string gait = "long";
  double perturbation = 1e-3;
  std::optional<double> tolerance, fd_step, newton_tolerance;
  std::string out;
  bool assert_periodic = false;
  double dt = 0.001;
  bool allow_out_of_range = false;
  bool roughness = false;
  bool full_state = false;
  bool no_impact_steps = false;
  double coulomb_friction = pdw::SimSettings{}.coulomb_friction;
};

// A walk and its stride maps (evolve/gait_walks.hpp), and what gait.json echoes of its source.
struct Walk {
  pdw::evolve::GaitWalk walk;
  nlohmann::json source;
};

Walk simplest_walk(const Options& o) {
  if (o.slope == 0.0 || o.slope == 0.1)  // the flag's Setting checked [0, 0.1]
    throw pdw::app::CommandFailed("--slope = " + pdw::evolve::setting_text(o.slope) + ": expected 0 < G < 0.1 (rad)", 2);
  const auto gait = o.gait == "short" ? analysis::SimplestGait::short_period : analysis::SimplestGait::long_period;
  const analysis::SimplestWalker model{.slope = o.slope};
  auto walk = pdw::evolve::simplest_gait_walk(model, gait, o.perturbation, o.steps);
  const Eigen::VectorXd gait_state = walk.period_one_gait;
  Walk w{std::move(walk), {}};
  w.source = {{"model", "simplest"},
              {"slope", o.slope},
              {"gait", o.gait},
              {"period_one_gait", std::vector<double>(gait_state.data(), gait_state.data() + gait_state.size())},
              {"start_perturbation", o.perturbation},
              {"absolute_tolerance", model.absolute_tolerance},
              {"relative_tolerance", model.relative_tolerance}};
  return w;
}

Walk walker_walk(const Options& o) {
  namespace evolve = pdw::evolve;
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker_file, o.allow_out_of_range);
  pdw::SimSettings sim;
  sim.dt = o.dt;
  sim.impact_steps = sim.persistent_contacts = !o.no_impact_steps;
  sim.coulomb_friction = o.coulomb_friction;
  evolve::WalkerGaitWalk walk = evolve::ode_gait_walk(file.walker, sim, o.steps, o.full_state);
  const auto because = walk.because;
  const bool section = walk.coordinates == evolve::WalkerCoordinates::section;
  Walk w{std::move(walk), pdw::io::walker_gait_source(o.walker_file, file.walker, sim)};
  w.source["coordinates"] = section ? "section" : "full_state";
  w.source["coordinates_because"] = because == evolve::CoordinatesBecause::asked ? "asked for (--full-state)"
                                    : because == evolve::CoordinatesBecause::knee_released
                                        ? "the heel strikes release the stance knee, which the section assumes resting"
                                        : "the stance knee rests on its stop after every heel strike";
  if (because == evolve::CoordinatesBecause::knee_released)
    std::cerr << "pdw analyse: the heel strikes release the stance knee: analysing the full state (8 coordinates)\n";
  return w;
}

Walk kneed_walk(const Options& o) {
  const pdw::io::KneedWalkerFile file = pdw::io::load_kneed_walker_file(o.walker_file, o.allow_out_of_range);
  for (const auto& w : file.warnings) std::cerr << "pdw analyse: warning: " << w << "\n";
  pdw::evolve::KneedWalker walker{file.mechanism, file.start, {}};
  walker.settings.ignore_mid_stance_scuff = file.ignore_mid_stance_scuff;
  return {pdw::evolve::kneed_gait_walk(walker, o.steps), pdw::io::kneed_gait_source(o.walker_file, file, walker.settings)};
}

void run(const Options& o) {
  Walk walk;
  if (!o.walker_file.empty()) {
    if (o.model == "simplest")
      throw pdw::app::CommandFailed("pdw analyse: --model simplest takes no WALKER.json (give --model ode or kneed with one)", 2);
    walk = o.model == "kneed" ? kneed_walk(o) : walker_walk(o);
  } else if (o.model == "simplest") {
    walk = simplest_walk(o);
  } else {
    throw pdw::app::CommandFailed("pdw analyse: give a WALKER.json or --model simplest (got --model '" + o.model + "')", 2);
  }
  // The ODE walker's defaults are looser than the reference model's (evolve/walker_analysis.hpp); the
  // exact model's strides are as clean as the reference model's and take its defaults.
  const bool ode = !o.walker_file.empty() && o.model != "kneed";
  analysis::AnalysisSettings settings = ode ? pdw::evolve::walker_analysis_settings() : analysis::AnalysisSettings{};
  if (o.tolerance) settings.periodicity_tolerance = settings.transient_tolerance = *o.tolerance;
  if (o.fd_step) settings.finite_difference_step = *o.fd_step;
  if (o.newton_tolerance) settings.newton_tolerance = *o.newton_tolerance;
  settings.probe_roughness = o.roughness;
  const analysis::GaitAnalysis report =
      analysis::analyse_gait(walk.walk.series, &walk.walk.map, settings, walk.walk.exact ? &*walk.walk.exact : nullptr);
  if (report.roughness) std::cerr << pdw::io::roughness_table(*report.roughness, walk.walk.series.coordinates);
  if (o.out.empty()) {
    std::cout << pdw::io::gait_json(report, walk.source).dump(2) << "\n";
  } else {
    pdw::io::write_gait_files(o.out, report, walk.source);
    namespace file = pdw::io::schema::file;
    std::cerr << "pdw analyse: wrote " << o.out << "/" << file::gait_json << ", " << o.out << "/" << file::return_map_csv << "\n";
  }
  if (o.assert_periodic) {
    const analysis::PeriodicityVerdict v = analysis::judge(report);
    if (!v.periodic_and_stable()) throw pdw::app::CommandFailed("not periodic and stable: " + v.explanation(), 1);
    std::cerr << "pdw analyse: periodic and stable: " << v.explanation() << "\n";
  }
}

void add(CLI::App& app) {
  auto options = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("analyse", "Analyse a gait: period, transient, return maps, Floquet multipliers");
  cmd->add_option("walker", options->walker_file, "Walker file (JSON) to simulate and analyse");
  cmd->add_option("--model", options->model,
                  "With a walker file: ode (the ODE walker, default) or kneed (the exact planar model, exact "
                  "Jacobian); without one: simplest (the reference model)")
      ->check(CLI::IsMember({"simplest", "ode", "kneed"}));
  pdw::app::add_setting_flag(*cmd, "--slope", options->slope,
                             pdw::app::number_setting(0, 0.1, "rad", "Slope gamma of the simplest walking model, 0 < G < 0.1"));
  pdw::app::add_setting_flag(*cmd, "--steps", options->steps, pdw::app::integer_setting(1, 10000000, "steps", "Steps to simulate"));
  cmd->add_option("--gait", options->gait, "Period-1 gait to start near (simplest model)")
      ->check(CLI::IsMember({"long", "short"}))
      ->capture_default_str();
  pdw::app::add_setting_flag(*cmd, "--perturb", options->perturbation,
                             pdw::app::number_setting(-1, 1, "", "Relative perturbation of the start's theta' (simplest model)"));
  pdw::app::add_setting_flag(*cmd, "--fd-step", options->fd_step,
                             pdw::app::number_setting(1e-12, 1, "section units",
                                                      "Finite-difference step of the Jacobian (default 1e-6; 1e-5 for a walker file in ODE)"));
  pdw::app::add_setting_flag(*cmd, "--newton-tolerance", options->newton_tolerance,
                             pdw::app::number_setting(1e-15, 1, "section units",
                                                      "Newton convergence |P(x) - x| (default 1e-11; 1e-9 for a walker file in ODE)"));
  pdw::app::add_setting_flag(*cmd, "--tolerance", options->tolerance,
                             pdw::app::number_setting(1e-15, 1, "section units",
                                                      "Periodicity and transient tolerance (default 1e-6)"));
  cmd->add_option("--out", options->out, "Folder for gait.json and return_map.csv (default: gait.json to stdout)");
  pdw::app::add_setting_flag(*cmd, "--dt", options->dt, pdw::app::field_setting("sim.dt", "Integration step of the ODE walker"));
  pdw::app::add_setting_flag(*cmd, "--coulomb-friction", options->coulomb_friction,
                             pdw::app::field_setting("sim.coulomb_friction", "ODE walker: friction of the feet, 0 = unbounded, else Coulomb's mu"));
  cmd->add_flag("--allow-out-of-range", options->allow_out_of_range, "Accept genes outside the paper's ranges");
  cmd->add_flag("--assert-periodic", options->assert_periodic, "Exit 1 unless the gait is periodic and stable");
  cmd->add_flag("--roughness", options->roughness,
                "Probe the stride map's smoothness: |P(x + h e_i) - P(x)| / h for h from 1e-7 to 1e-2, into gait.json and a table on stderr");
  cmd->add_flag("--no-impact-steps", options->no_impact_steps,
                "ODE walker: located impacts without their own impulse steps, contacts re-made by ODE each step (the earlier step loop, for comparison)");
  cmd->add_flag("--full-state", options->full_state,
                "ODE walker: analyse the full planar state (8 coordinates, the stance knee too) instead of the 6-coordinate section");
  cmd->callback([options] { run(*options); });
}

const pdw::app::CommandRegistration registration{"analyse", 50, add};

}  // namespace
