#include "commands/analyse.hpp"

#include "commands/failure.hpp"
#include "commands/walker_input.hpp"
#include "evolve/config_field.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"
#include "models/simplest/simplest_model.hpp"

namespace pdw::commands {
namespace {

std::unique_ptr<models::Model> model_of(const AnalyseRequest& r, const Note& note) {
  if (!r.walker.file.empty()) {
    if (r.model == "simplest") bad_request("pdw analyse: " + field("model") + " simplest takes no WALKER.json (give " + field("model") + " ode or kneed with one)");
    return open_model(r.walker, {.model = r.model, .sim = r.sim, .full_state = r.full_state}, note);
  }
  if (r.model != "simplest") bad_request("pdw analyse: give a WALKER.json or " + field("model") + " simplest (got " + field("model") + " '" + r.model + "')");
  if (!(r.slope > 0.0 && r.slope < 0.1))
    bad_request(field("slope") + " = " + evolve::setting_text(r.slope) + ": expected 0 < G < 0.1 (rad)");
  return models::simplest::simplest_model(r.slope, r.gait, r.perturbation);
}

}  // namespace

AnalyseResult analyse(const AnalyseRequest& r, const Note& note) { return analyse(*model_of(r, note), r, note); }

AnalyseResult analyse(const models::Model& model, const AnalyseRequest& r, const Note& note) {
  const models::Walk walk = model.walk(r.steps);
  for (const auto& line : walk.notes) say(note, line);
  analysis::AnalysisSettings settings = evolve::with_overrides(model.analysis_defaults(), r.overrides);
  settings.probe_roughness = r.roughness;
  AnalyseResult result;
  result.model = model.name();
  result.report = analysis::analyse_gait(walk.series, &walk.map, settings, walk.exact ? &*walk.exact : nullptr);
  if (result.report.roughness) result.roughness_table = io::roughness_table(*result.report.roughness, walk.series.coordinates);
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
