#include "models/rimless/rimless_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "io/walker_json.hpp"

namespace pdw::models::rimless {
namespace {

using nlohmann::json;
namespace wj = io::walker_json;

class RimlessModel final : public Model {
 public:
  RimlessModel(WheelFile file, std::string source) : w_(file.wheel), start_(file.start_omega), source_(std::move(source)) {}

  std::string name() const override { return "rimless_wheel"; }
  std::vector<Parameter> parameters() const override {
    return {{"spokes", double(w_.spokes), "", "number of spokes n (α = π / n)"},
            {"spoke_length", w_.spoke_length, "m", "spoke length l, hub to foot"},
            {"hub_mass", w_.hub_mass, "kg", "point mass at the hub (the spokes are massless)"},
            {"gravity", w_.gravity, "m/s^2", "g"},
            {"slope", w_.slope, "rad", "γ"}};
  }
  double slope() const override { return w_.slope; }
  std::vector<std::string> section_coordinates() const override { return rimless::section_coordinates(); }
  std::optional<Eigen::VectorXd> start() const override { return Eigen::VectorXd::Constant(1, start_); }
  analysis::StrideMap stride_map() const override { return rimless_stride_map(w_); }
  analysis::StrideMapFamily family() const override { return rimless_family(w_); }
  std::optional<analysis::Disturbance> step_down(double height) const override {
    step_down_strike_angle(w_, height);  // throws for a height no spoke reaches
    return [w = w_, height](const Eigen::VectorXd& x) { return rimless_step_down(w, height, x); };
  }
  Trajectory simulate(const SimulationLimits& limits) const override;
  std::unique_ptr<Model> tightened(const Tightening& t) const override {
    auto tight = std::make_unique<RimlessModel>(*this);
    tighten_integrator(tight->w_, t);
    return tight;
  }
  std::string numerical_settings() const override { return integrator_settings(w_); }
  json source() const override {
    return {{"model", name()}, {"walker_file", source_}, {"walker", walker_json()},
            {"settings", {{"absolute_tolerance", w_.absolute_tolerance}, {"relative_tolerance", w_.relative_tolerance},
                          {"max_step", w_.max_step}}}};
  }
  bool takes_slope(double slope) const override { return slope > 0 && slope < 0.5 * std::numbers::pi; }
  std::string slope_range() const override { return "0 < slope < pi/2 rad (the wheel rolls down it)"; }

 private:
  json walker_json() const {
    return {{"spokes", w_.spokes}, {"spoke_length", w_.spoke_length}, {"hub_mass", w_.hub_mass},
            {"gravity", w_.gravity}, {"slope", w_.slope}, {"start", {{"omega", start_}}}};
  }
  RimlessWheel w_;
  double start_;
  std::string source_;
};

Trajectory RimlessModel::simulate(const SimulationLimits& limits) const {
  const WheelWalk walk = rimless_walk(w_, start_, limits.max_steps, limits.max_time, limits.sample_interval);
  Trajectory t;
  t.outcome = walk.ok ? "walking" : "stalled";
  t.reason = walk.ok ? (limits.max_steps > 0 && walk.steps >= limits.max_steps ? "reached the step limit" : "reached the time limit")
                     : walk.failure;
  t.steps = walk.steps;
  t.time = walk.time;
  t.columns = {"t", "hub_y", "hub_z", "theta", "omega", "spoke", "energy"};
  for (const WheelSample& s : walk.samples) {
    const Eigen::Vector2d hub = hub_position(w_, s.theta, s.foot_y);
    t.rows.push_back({s.time, hub.x(), hub.y(), s.theta, s.omega, double(s.spoke), energy(w_, s.theta, s.omega, s.foot_y)});
  }
  for (const WheelImpact& i : walk.impacts) {
    GaitEvent e;
    e.kind = GaitEventKind::heel_strike;
    e.time = i.time;
    e.leg = i.spoke;
    e.step = i.step;
    e.foot_y = i.foot_y;
    e.hip_y = i.hub_y;
    t.events.push_back(e);
  }
  if (limits.frame_interval > 0) {
    const WheelWalk drawn = rimless_walk(w_, start_, limits.max_steps, limits.max_time, limits.frame_interval);
    std::size_t impact = 0;
    for (const WheelSample& s : drawn.samples) {
      while (impact < drawn.impacts.size() && drawn.impacts[impact].time <= s.time) ++impact;
      t.frames.push_back(rimless_scene(w_, s, int(impact)));
    }
  }
  const double start_y = hub_position(w_, -w_.half_angle(), 0.0).x();
  const double end_y = walk.impacts.empty() ? start_y : walk.impacts.back().hub_y;
  t.summary = {{"outcome", t.outcome}, {"reason", t.reason}, {"steps", t.steps}, {"sim_time", t.time},
               {"distance", end_y - start_y},  // hub travel down the slope, impact to impact
               {"walker", walker_json()},
               {"model", {{"model", name()}, {"absolute_tolerance", w_.absolute_tolerance}, {"relative_tolerance", w_.relative_tolerance}}},
               {"settings", {{"max_steps", limits.max_steps}, {"max_time", limits.max_time}, {"sample_interval", limits.sample_interval}}}};
  return t;
}

}  // namespace

WheelFile parse(const json& doc, const std::string& source) {
  wj::reject_unknown_keys(doc, {"format", "model", "spokes", "spoke_length", "hub_mass", "gravity", "slope", "start", "provenance"},
                          source, "");
  if (doc.contains("format") && doc["format"] != "pdw-walker/1")
    wj::fail(source, "'format' is " + wj::shown(doc["format"]) + ", expected \"pdw-walker/1\"");
  WheelFile f;
  if (!doc.contains("spokes")) wj::fail(source, "missing key 'spokes' (an integer >= 3)");
  if (!doc["spokes"].is_number_integer() || doc["spokes"].get<long long>() < 3 || doc["spokes"].get<long long>() > 1000)
    wj::fail(source, "'spokes' is " + wj::shown(doc["spokes"]) + ", expected an integer in [3, 1000]");
  f.wheel.spokes = doc["spokes"].get<int>();
  f.wheel.spoke_length = wj::number(doc, "spoke_length", source, "");
  f.wheel.hub_mass = wj::number(doc, "hub_mass", source, "");
  f.wheel.gravity = wj::number(doc, "gravity", source, "");
  f.wheel.slope = wj::number(doc, "slope", source, "");
  const auto positive = [&](const char* key, double v, const char* unit) {
    if (!(v > 0 && std::isfinite(v))) wj::fail(source, std::string("'") + key + "' is " + wj::shown(doc[key]) + ", expected a number > 0 [" + unit + "]");
  };
  positive("spoke_length", f.wheel.spoke_length, "m");
  positive("hub_mass", f.wheel.hub_mass, "kg");
  positive("gravity", f.wheel.gravity, "m/s^2");
  if (!(f.wheel.slope > 0 && f.wheel.slope < 0.5 * std::numbers::pi))
    wj::fail(source, "'slope' is " + wj::shown(doc["slope"]) + ", expected 0 < slope < pi/2 [rad] (the wheel rolls down it)");
  const json& start = wj::object(doc, "start", source, "", "omega: the rate just after an impact [rad/s]");
  wj::reject_unknown_keys(start, {"omega"}, source, "start.");
  f.start_omega = wj::number(start, "omega", source, "start.");
  if (!(f.start_omega > 0 && std::isfinite(f.start_omega)))
    wj::fail(source, "'start.omega' is " + wj::shown(start["omega"]) + ", expected a rate > 0 [rad/s] (rolling down the slope)");
  return f;
}

std::unique_ptr<Model> open(const json& doc, const std::string& source) {
  return std::make_unique<RimlessModel>(parse(doc, source), source);
}

}  // namespace pdw::models::rimless
