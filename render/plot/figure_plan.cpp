#include "render/plot/figure_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <set>

#include "io/output_schema.hpp"
#include "render/plot/csv_table.hpp"
#include "render/plot/evolution_figures.hpp"
#include "render/plot/gait_summary.hpp"
#include "render/plot/gnuplot_text.hpp"
#include "render/plot/return_map_figure.hpp"
#include "render/plot/step_figures.hpp"
#include "render/plot/sweep_figures.hpp"
#include "render/plot/sweep_summary.hpp"
#include "render/plot/trajectory_figures.hpp"

namespace pdw::plot {
namespace {

namespace schema = io::schema;
namespace return_map = schema::return_map;
namespace trajectory = schema::trajectory;
namespace evolution = schema::evolution;

bool any_finite(const std::vector<double>& values) {
  return std::any_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Every value the same: a coordinate that never moves.
bool constant(const std::vector<double>& values) {
  return std::adjacent_find(values.begin(), values.end(), std::not_equal_to<>()) == values.end();
}

// Figure names stay unique even when two coordinate names sanitise alike.
class Names {
 public:
  std::string take(const std::string& wanted) {
    std::string name = wanted;
    for (int k = 2; used_.count(name); ++k) name = wanted + "_" + std::to_string(k);
    used_.insert(name);
    return name;
  }

 private:
  std::set<std::string> used_;
};

// The hip height over the last readable_steps steps (from the heel strike that starts them to the
// end of the samples), the heel strikes in it marked; the whole walk when it is no longer.
HipHeightData last_steps_of_hip_height(const std::vector<double>& t, const std::vector<double>& height,
                                       const std::vector<double>& strikes) {
  HipHeightData d;
  const bool long_walk = strikes.size() > readable_steps;
  const double from = long_walk ? strikes[strikes.size() - 1 - readable_steps] : -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from) continue;
    d.time.push_back(t[k]);
    d.height.push_back(height[k]);
  }
  if (d.time.empty()) return {t, height, {}, {}, {}};  // strikes past the samples: draw them all
  for (double s : strikes) {
    if (s < from) continue;
    d.strike_time.push_back(s);
    d.strike_height.push_back(interpolate(t, height, s));
  }
  if (long_walk)
    d.window = "the last " + std::to_string(readable_steps) + " of " + std::to_string(strikes.size()) + " steps";
  return d;
}

struct Planner {
  const PlotInputs& in;
  const FigureOptions& options;
  FigurePlan plan;
  Names names;
  std::optional<GaitSummary> gait;

  void warn(const std::string& text) { plan.warnings.push_back(text); }
  void skip(const std::string& text) { plan.skipped.push_back(text); }

  void return_maps() {
    if (!in.return_map_csv) return skip("return maps: no return_map.csv");
    const CsvTable table = CsvTable::parse(in.return_map_csv->text, in.return_map_csv->path);
    const std::string& src = table.source();
    if (table.rows() == 0) return skip("return maps: " + src + " has no rows");
    std::vector<bool> transient(table.rows(), false);
    if (table.has(return_map::transient)) {
      const auto flags = table.numbers(return_map::transient);
      for (std::size_t k = 0; k < flags.size(); ++k) transient[k] = flags[k] != 0.0;
    } else {
      warn(src + ": no column 'transient': every step drawn as converged");
    }

    if (table.has(return_map::period_n) && table.has(return_map::period_n1)) {
      ReturnMapData d{"step period", "", table.numbers(return_map::period_n), table.numbers(return_map::period_n1),
                      transient, {}, "limit cycle"};
      // The analyser gives no fixed point of the period; the last k converged pairs of a
      // period-k gait are the points of its cycle.
      if (gait && gait->period && *gait->period >= 1) {
        const std::size_t k = static_cast<std::size_t>(*gait->period);
        for (std::size_t r = d.current.size(); r-- > 0 && d.marks.size() < k;) {
          if (!transient[r]) d.marks.insert(d.marks.begin(), {d.current[r], d.next[r]});
        }
        d.marks_label = "limit cycle (last " + std::to_string(d.marks.size()) + " converged)";
      }
      plan.figures.push_back(return_map_figure(names.take("return_map_period"), d, options));
    } else {
      warn(src + ": no columns 'period_n', 'period_n1': no step-period return map");
    }

    std::vector<std::string> coordinates;
    if (gait && !gait->section_coordinates.empty()) {
      coordinates = gait->section_coordinates;
    } else {
      for (const auto& column : table.header()) {
        if (column.size() > 3 && column.ends_with(return_map::at_n1)) {
          const std::string base = column.substr(0, column.size() - std::string_view(return_map::at_n1).size());
          if (base + return_map::at_n != return_map::period_n && table.has(base + return_map::at_n)) coordinates.push_back(base);
        }
      }
    }
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
      const std::string& c = coordinates[i];
      if (!table.has(c + return_map::at_n) || !table.has(c + return_map::at_n1)) {
        warn(src + ": no columns '" + c + "_n', '" + c + "_n1': no return map of " + c);
        continue;
      }
      ReturnMapData d{c, "", table.numbers(c + return_map::at_n), table.numbers(c + return_map::at_n1), transient, {}, "fixed point"};
      if (gait && i < gait->fixed_point.size() && gait->section_coordinates.size() == coordinates.size()) {
        d.marks.push_back({gait->fixed_point[i], gait->fixed_point[i]});
      }
      plan.figures.push_back(return_map_figure(names.take("return_map_" + file_stem(c)), d, options));
    }
  }

  void step_series() {
    if (!gait) return skip("step period, step length: no gait.json");
    const std::string& src = in.gait_json->path;
    const auto one = [&](const std::optional<std::vector<double>>& values, const char* key,
                         const char* quantity, const char* unit, const char* name) {
      if (!values) return warn(src + ": no key '" + key + "': no " + quantity + " figure");
      if (!any_finite(*values)) return skip(std::string(quantity) + ": '" + key + "' has no finite value in " + src);
      plan.figures.push_back(step_series_figure(
          names.take(name), StepSeries{quantity, unit, *values, gait->transient_steps}, options));
    };
    one(gait->step_periods, schema::gait::step_periods, "step period", "", "step_period");
    one(gait->step_lengths, schema::gait::step_lengths, "step length", "", "step_length");
  }

  void trajectory() {
    if (!in.trajectory_csv) return skip("hip height, phase portraits: no trajectory.csv");
    const CsvTable table = CsvTable::parse(in.trajectory_csv->text, in.trajectory_csv->path);
    const std::string& src = table.source();
    if (table.rows() == 0) return skip("hip height, phase portraits: " + src + " has no rows");
    if (!table.has(trajectory::time)) return warn(src + ": no column 't': no trajectory figures");
    const auto t = table.numbers(trajectory::time);

    std::vector<double> strikes;
    if (in.events_csv) {
      const CsvTable events = CsvTable::parse(in.events_csv->text, in.events_csv->path);
      if (events.has(schema::events::time) && events.has(schema::events::kind)) {
        const auto et = events.numbers(schema::events::time);
        const auto kind = events.strings(schema::events::kind);
        for (std::size_t k = 0; k < et.size(); ++k) {
          if (kind[k] == schema::events::heel_strike) strikes.push_back(et[k]);
        }
      } else {
        warn(events.source() + ": no columns 't', 'kind': heel strikes not marked");
      }
    }

    // The body's height is measured along the slope normal: z in the simulation's world frame.  A
    // legged walker's body is its hip, a rimless wheel's its hub; a trajectory of sections (the
    // simplest walker's) has no body.
    const std::pair<const char*, const char*> bodies[] = {{trajectory::hip_height, "hip"}, {trajectory::hub_height, "hub"}};
    const auto* body = std::find_if(std::begin(bodies), std::end(bodies), [&](const auto& b) { return table.has(b.first); });
    if (body == std::end(bodies)) {
      skip("body height: no column 'hip_z' or 'hub_z' in " + src);
    } else if (any_finite(table.numbers(body->first))) {
      HipHeightData d = last_steps_of_hip_height(t, table.numbers(body->first), strikes);
      d.body = body->second;
      plan.figures.push_back(hip_height_figure(names.take(std::string(body->second) + "_height"), d, options));
    } else {
      warn(src + ": no finite value in column '" + body->first + "': no " + body->second + " height figure");
    }

    // The limit cycle starts at the heel strike that ends the transient.
    std::optional<double> cycle_start;
    if (gait && gait->transient_steps && *gait->transient_steps > 0 &&
        static_cast<std::size_t>(*gait->transient_steps) <= strikes.size()) {
      cycle_start = strikes[static_cast<std::size_t>(*gait->transient_steps) - 1];
    }
    // Each model's portraits are those of its own columns: a portrait none of whose rate columns
    // is in the table belongs to another model and is not planned.  An angle that never moves (the
    // compass gait's locked knees) is no curve.
    const auto portrait = [&](const char* name, const char* title,
                              std::vector<std::pair<std::string, std::string>> columns,
                              std::vector<std::string> labels) {
      if (std::none_of(columns.begin(), columns.end(), [&](const auto& c) { return table.has(c.second); }))
        return;
      PhasePortraitData d{title, t, {}, cycle_start};
      std::vector<std::string> still;
      for (std::size_t k = 0; k < columns.size(); ++k) {
        const auto& [angle, rate] = columns[k];
        if (!table.has(angle) || !table.has(rate)) {
          warn(src + ": no columns '" + angle + "', '" + rate + "': " + labels[k] + " left out");
          continue;
        }
        PhaseCurve curve{labels[k], table.numbers(angle), table.numbers(rate)};
        if (!any_finite(curve.angle) || !any_finite(curve.rate)) {
          warn(src + ": columns '" + angle + "', '" + rate + "' have no finite value: " + labels[k] + " left out");
          continue;
        }
        if (constant(curve.angle) && constant(curve.rate)) {
          still.push_back(labels[k]);
          continue;
        }
        d.curves.push_back(std::move(curve));
      }
      for (const auto& label : still) skip(std::string(name) + ": " + label + " does not move in " + src + ": left out");
      if (d.curves.empty()) return skip(std::string(name) + (still.empty() ? ": no angle columns in " : ": no angle moves in ") + src);
      plan.figures.push_back(phase_portrait_figure(names.take(name), d, options));
    };
    portrait("phase_hip", "Phase portrait: hip angle", {{trajectory::hip_angle, trajectory::hip_rate}}, {"hip"});
    portrait("phase_knees", "Phase portrait: knee angles",
             {{trajectory::knee0, trajectory::knee0_rate}, {trajectory::knee1, trajectory::knee1_rate}}, {"knee 0", "knee 1"});
    portrait("phase_spoke", "Phase portrait: stance spoke angle", {{trajectory::spoke_angle, trajectory::spoke_rate}}, {"stance spoke"});
  }

  void evolution() {
    if (!in.evolution_csv) return skip("evolution: no evolution.csv");
    const CsvTable table = CsvTable::parse(in.evolution_csv->text, in.evolution_csv->path);
    const std::string& src = table.source();
    if (table.rows() == 0) return skip("evolution: " + src + " has no rows");
    if (!table.has(evolution::generation)) return warn(src + ": no column 'generation': no evolution figures");
    const auto generation = table.numbers(evolution::generation);
    std::vector<std::string> stage;
    if (table.has(evolution::stage)) {
      stage = table.strings(evolution::stage);
      // evolve writes the stage's number and its name: label boundaries "2 (name)".
      if (table.has(evolution::stage_name)) {
        const auto names = table.strings(evolution::stage_name);
        for (std::size_t k = 0; k < stage.size(); ++k) {
          if (!names[k].empty()) stage[k] += " (" + names[k] + ")";
        }
      }
    } else {
      warn(src + ": no column 'stage': stage boundaries not marked");
    }
    const auto figure = [&](const char* name, const char* title, const char* ylabel,
                            std::vector<std::pair<std::string, std::string>> columns) {
      GenerationData d{title, ylabel, generation, stage, {}};
      for (const auto& [column, label] : columns) {
        if (!table.has(column)) {
          warn(src + ": no column '" + column + "': curve '" + label + "' left out");
          continue;
        }
        auto values = table.numbers(column);
        if (!any_finite(values)) {
          warn(src + ": column '" + column + "' has no finite value: curve '" + label + "' left out");
          continue;
        }
        d.curves.push_back({label, std::move(values)});
      }
      if (d.curves.empty()) return skip(std::string(name) + ": none of its columns in " + src);
      plan.figures.push_back(generation_figure(names.take(name), d, options));
    };
    figure("evolution_fitness", "Fitness per generation", "fitness",
           {{evolution::best, "best"}, {evolution::mean, "mean"}});
    figure("evolution_steps", "Steps walked by the best walker", "steps walked by the best walker", {{evolution::best_steps, "best walker"}});
  }

  void sweep() {
    if (!in.sweep_json) return skip("bifurcation, multipliers: no sweep.json");
    const SweepSummary s = parse_sweep_summary(in.sweep_json->text, in.sweep_json->path);
    if (s.branches.empty() && s.brute_force.empty())
      return skip("bifurcation: " + in.sweep_json->path + " has no branch and no brute-force sample");
    plan.figures.push_back(bifurcation_figure(names.take("bifurcation"), s, -1, options));
    if (!s.section_coordinates.empty())
      plan.figures.push_back(bifurcation_figure(names.take("bifurcation_" + file_stem(s.section_coordinates.front())),
                                                s, 0, options));
    if (s.branches.empty()) return skip("multipliers: " + in.sweep_json->path + " has no branch");
    plan.figures.push_back(multiplier_figure(names.take("multipliers"), s, options));
  }
};

}  // namespace

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(it - x.begin());
  const double span = x[k] - x[k - 1];
  if (!(span > 0.0)) return y[k];
  const double w = (at - x[k - 1]) / span;
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

FigurePlan plan_figures(const PlotInputs& inputs, const FigureOptions& options) {
  Planner p{inputs, options, {}, {}, std::nullopt};
  // Each group of figures on its own: a malformed input fails its figures, not the others'.
  const auto group = [&p](const char* figures, const auto& plan_them) {
    try {
      plan_them();
    } catch (const std::exception& e) {
      p.plan.failures.push_back(std::string(figures) + ": " + e.what());
    }
  };
  group("gait summary (step series, cycle marks)", [&] {
    if (inputs.gait_json) p.gait = parse_gait_summary(inputs.gait_json->text, inputs.gait_json->path);
  });
  group("return maps", [&] { p.return_maps(); });
  group("step period, step length", [&] { p.step_series(); });
  group("hip height, phase portraits", [&] { p.trajectory(); });
  group("evolution", [&] { p.evolution(); });
  group("bifurcation, multipliers", [&] { p.sweep(); });
  return std::move(p.plan);
}

}  // namespace pdw::plot
