#include "commands/analyse.hpp"

#include "commands/failure.hpp"
#include "commands/walker_input.hpp"
#include "evolve/config_field.hpp"
#include "evolve/gait_walks.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"

namespace pdw::commands {
namespace {

// A walk and its stride maps, and what gait.json echoes of its source.
struct Walk {
  evolve::GaitWalk walk;
  nlohmann::json source;
};

Walk simplest_walk(const AnalyseRequest& r) {
  if (!(r.slope > 0.0 && r.slope < 0.1))
    bad_request("--slope = " + evolve::setting_text(r.slope) + ": expected 0 < G < 0.1 (rad)");
  const analysis::SimplestWalker model{.slope = r.slope};
  auto walk = evolve::simplest_gait_walk(
      model, r.gait == "short" ? analysis::SimplestGait::short_period : analysis::SimplestGait::long_period, r.perturbation, r.steps);
  nlohmann::json source = io::simplest_gait_source(model, r.gait, walk.period_one_gait, r.perturbation);
  return {std::move(walk), std::move(source)};
}

Walk ode_walk(const AnalyseRequest& r, const Note& note) {
  const io::WalkerFile file = read_walker(r.walker, note);
  evolve::WalkerGaitWalk walk = evolve::ode_gait_walk(file.walker, r.sim, r.steps, r.full_state);
  if (walk.because == evolve::CoordinatesBecause::knee_released)
    say(note, "the heel strikes release the stance knee: analysing the full state (8 coordinates)");
  nlohmann::json source = io::walker_gait_source(r.walker.file, file.walker, r.sim);
  source["coordinates"] = walk.coordinates == evolve::WalkerCoordinates::section ? "section" : "full_state";
  source["coordinates_because"] = evolve::to_string(walk.because);
  return {std::move(walk), std::move(source)};
}

Walk kneed_walk(const AnalyseRequest& r, const Note& note) {
  const io::KneedWalkerFile file = read_kneed_walker(r.walker, note);
  const evolve::KneedWalker walker = io::kneed_walker(file);
  return {evolve::kneed_gait_walk(walker, r.steps), io::kneed_gait_source(r.walker.file, file, walker.settings)};
}

Walk walk_of(const AnalyseRequest& r, const Note& note) {
  if (!r.walker.file.empty()) {
    if (r.model == "simplest") bad_request("pdw analyse: --model simplest takes no WALKER.json (give --model ode or kneed with one)");
    return r.model == "kneed" ? kneed_walk(r, note) : ode_walk(r, note);
  }
  if (r.model == "simplest") return simplest_walk(r);
  bad_request("pdw analyse: give a WALKER.json or --model simplest (got --model '" + r.model + "')");
}

}  // namespace

AnalyseResult analyse(const AnalyseRequest& r, const Note& note) {
  const Walk walk = walk_of(r, note);
  // The ODE walker's defaults are looser than the reference model's (evolve/walker_analysis.hpp); the
  // exact model's strides are as clean as the reference model's and take its defaults.
  const bool ode = !r.walker.file.empty() && r.model != "kneed";
  analysis::AnalysisSettings settings =
      evolve::with_overrides(ode ? evolve::walker_analysis_settings() : analysis::AnalysisSettings{}, r.overrides);
  settings.probe_roughness = r.roughness;
  AnalyseResult result;
  result.report = analysis::analyse_gait(walk.walk.series, &walk.walk.map, settings, walk.walk.exact ? &*walk.walk.exact : nullptr);
  if (result.report.roughness) result.roughness_table = io::roughness_table(*result.report.roughness, walk.walk.series.coordinates);
  result.gait = io::gait_json(result.report, walk.source);
  result.verdict = analysis::judge(result.report);
  if (!r.out.empty()) {
    io::write_gait_files(r.out, result.report, walk.source);
    namespace file = io::schema::file;
    result.written = {r.out / file::gait_json, r.out / file::return_map_csv};
  }
  return result;
}

}  // namespace pdw::commands
