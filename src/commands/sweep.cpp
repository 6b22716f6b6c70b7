#include "commands/sweep.hpp"

#include <algorithm>
#include <sstream>

#include "analysis/periodicity.hpp"
#include "commands/failure.hpp"
#include "core/number_text.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"
#include "io/slope_range.hpp"
#include "io/sweep_files.hpp"
#include "models/registry.hpp"
#include "models/simplest/simplest_model.hpp"

namespace pdw::commands {
namespace {

[[noreturn]] void bad(const Message& what) { bad_request("pdw sweep: " + what); }

// As messages always gave slopes: 6 significant digits.
std::string str(double v) { return significant_text(v, 6); }

// A model to sweep, and what sweep.json echoes of it.
struct Model {
  evolve::SweepModel sweep;
  nlohmann::json source;
};

double choose_start(const SweepRequest& r, const std::vector<double>& slopes, double own) {
  const double s = r.start_slope.value_or(own < slopes.front() || own > slopes.back() ? slopes.front() : own);
  if (s < slopes.front() || s > slopes.back())
    bad(field("start_slope") + " " + str(s) + " lies outside " + field("slopes") + " [" + str(slopes.front()) + ", " + str(slopes.back()) + "]");
  return s;
}

Model simplest_model(const SweepRequest& r, const std::vector<double>& slopes) {
  for (double g : slopes)
    if (!(g > 0.0 && g < 0.1)) bad(field("slopes") + " '" + r.slopes + "': slope " + str(g) + " out of range for the simplest model, expected 0 < slope < 0.1");
  const double own = std::clamp(evolve::simplest_own_slope, slopes.front(), slopes.back());
  const auto model = models::simplest::simplest_model(evolve::simplest_own_slope);
  const double start = choose_start(r, slopes, own);
  return {model->sweep_model(start, slopes.front(), r.walk_steps), model->sweep_source(start, r.walk_steps)};
}

// A walker file's own model (or, for a gene walker, the one --model names).
Model walker_model(const SweepRequest& r, const std::vector<double>& slopes) {
  const auto model = models::open_walker_file(r.walker.file, {.model = r.model, .allow_out_of_range = r.walker.allow_out_of_range, .sim = r.sim});
  for (double g : slopes)
    if (!model->takes_slope(g)) bad(field("slopes") + " '" + r.slopes + "': slope " + str(g) + " out of range, expected " + model->slope_range());
  if (r.overrides.fd_step && model->has_exact_jacobian())
    bad(field("fd_step") + ": the " + (model->name() == "mechanism" ? "exact model" : model->name()) +
        "'s Jacobian is exact, no finite differences to set");
  const double start = choose_start(r, slopes, model->slope());
  Model m{model->sweep_model(start, slopes.front(), r.walk_steps), model->sweep_source(start, r.walk_steps)};
  const std::vector<std::string> warnings = model->warnings();
  m.sweep.warnings.insert(m.sweep.warnings.begin(), warnings.begin(), warnings.end());
  return m;
}

Model model_of(const SweepRequest& r, const std::vector<double>& slopes) {
  if (!r.walker.file.empty()) {
    if (r.model == "simplest") bad("give a WALKER.json or " + field("model") + " simplest, not both");
    return walker_model(r, slopes);
  }
  if (r.model == "simplest") return simplest_model(r, slopes);
  if (!r.model.empty()) bad(field("model") + " " + r.model + " sweeps a walker: give its WALKER.json");
  bad("give a WALKER.json or " + field("model") + " simplest (got " + field("model") + " '" + r.model + "')");
}

}  // namespace

SweepOutcome sweep(const SweepRequest& r, const Note& note) {
  io::SlopeRange range;
  try {
    range = io::parse_slope_range(r.slopes);
  } catch (const io::SlopeRangeError& e) {
    bad(field("slopes") + " " + e.what());
  }
  // Period k shows in max(tail_steps, 2k) k-step comparisons: fewer kept steps than period 1 needs
  // would call every gait "not settled".
  const int fewest = analysis::tail_comparisons(1, analysis::AnalysisSettings{}) + 1;
  if (r.overrides.kept && *r.overrides.kept < fewest)
    bad(field("kept") + " " + std::to_string(*r.overrides.kept) + ": too few to tell a period, expected >= " + std::to_string(fewest) +
        " (period k needs max(" + std::to_string(fewest - 1) + ", 2k) + k)");
  SweepOutcome o;
  o.settings = r.settings;
  // Continuation steps no longer in slope than the grid, so the branches are as fine as the diagram.
  const double span = range.slopes.back() - range.slopes.front();
  o.settings.continuation.max_slope_step = range.step > 0 ? range.step : std::max(span, 1e-4);
  Model m;
  try {
    m = model_of(r, range.slopes);
    evolve::configure_sweep(m.sweep, r.overrides, o.settings);
    std::ostringstream start;
    start << range.slopes.size() << " slopes " << range.slopes.front() << " .. " << range.slopes.back()
          << ", period-1 orbit from slope " << m.sweep.start.slope;
    say(note, start.str());
    o.result = analysis::sweep_slopes(m.sweep.family, range.slopes, m.sweep.start, o.settings);
  } catch (const analysis::NoOrbitAtStart& e) {
    unsuccessful(std::string("pdw sweep: ") + e.what());
  }
  o.warnings = m.sweep.warnings;
  o.report = io::sweep_report(o.result);
  const io::SweepContext context{m.source, io::slopes_json(range), m.sweep.coordinates, m.sweep.warnings};
  o.sweep = io::sweep_json(o.result, o.settings, context);
  if (!r.out.empty()) {
    io::write_sweep_files(r.out, o.result, o.settings, context);
    namespace file = io::schema::file;
    o.written = {r.out / file::sweep_json, r.out / file::sweep_csv};
  }
  return o;
}

}  // namespace pdw::commands
