#include "models/simplest/simplest_model.hpp"

#include <cmath>
#include <stdexcept>

#include "core/number_text.hpp"
#include "analysis/simplest_walker.hpp"
#include "evolve/gait_walks.hpp"
#include "io/gait_files.hpp"
#include "io/sweep_files.hpp"
#include "io/walker_json.hpp"

namespace pdw::models::simplest {
namespace {

using nlohmann::json;

class SimplestModel final : public Model {
 public:
  SimplestModel(double slope, std::string gait, double perturbation, std::string source)
      : model_{.slope = slope}, gait_(std::move(gait)), perturbation_(perturbation), source_(std::move(source)) {}

  std::string name() const override { return "simplest"; }
  std::vector<Parameter> parameters() const override { return {{"slope", model_.slope, "rad", "γ, 0 < γ < 0.1"}}; }
  double slope() const override { return model_.slope; }
  std::vector<std::string> section_coordinates() const override { return analysis::simplest_walker_coordinates(); }
  std::optional<Eigen::VectorXd> start() const override {
    const Eigen::VectorXd g = analysis::simplest_walker_period_one_gait(model_.slope, gait());
    return analysis::simplest_walker_section(g(0), g(1) * (1.0 + perturbation_));
  }
  analysis::StrideMap stride_map() const override { return analysis::simplest_walker_stride_map(model_); }
  analysis::StrideMapFamily family() const override { return analysis::simplest_walker_family(model_); }
  Trajectory simulate(const SimulationLimits& limits) const override;
  std::unique_ptr<Model> tightened(const Tightening& t) const override {
    auto tight = std::make_unique<SimplestModel>(*this);
    tighten_integrator(tight->model_, t);
    return tight;
  }
  std::string numerical_settings() const override { return integrator_settings(model_); }

  json source() const override {
    json s = {{"model", "simplest"}, {"slope", model_.slope}, {"gait", gait_}, {"perturbation", perturbation_}};
    if (!source_.empty()) s["walker_file"] = source_;
    return s;
  }
  Walk walk(int steps) const override {
    evolve::SimplestGaitWalk w = evolve::simplest_gait_walk(model_, gait(), perturbation_, steps);
    json source = io::simplest_gait_source(model_, gait_, w.period_one_gait, perturbation_);
    if (!source_.empty()) source["walker_file"] = source_;
    return {std::move(w.series), std::move(w.map), std::nullopt, std::move(source), {}};
  }
  evolve::SweepModel sweep_model(double start_slope, double first_slope, int) const override {
    return evolve::simplest_sweep_model(start_slope, first_slope);
  }
  json sweep_source(double start_slope, int) const override {
    json s = io::simplest_sweep_source(start_slope);
    if (!source_.empty()) s["walker_file"] = source_;
    return s;
  }
  bool takes_slope(double slope) const override { return slope > 0.0 && slope < 0.1; }
  std::string slope_range() const override { return "0 < slope < 0.1 (the simplest model)"; }

 private:
  analysis::SimplestGait gait() const {
    return gait_ == "short" ? analysis::SimplestGait::short_period : analysis::SimplestGait::long_period;
  }
  analysis::SimplestWalker model_;
  std::string gait_;
  double perturbation_;
  std::string source_;
};

// The model's own walk, one row per heel strike (its sections): the simplest walker has no
// sampled trajectory between impacts.  Energy in M l g: ½ θ'² + cos(θ − γ), less sin γ per
// unit travelled down the slope.
Trajectory SimplestModel::simulate(const SimulationLimits& limits) const {
  const analysis::StrideMap map = stride_map();
  Trajectory t;
  t.columns = {"t", "theta", "theta_dot", "phi", "phi_dot", "energy"};
  Eigen::VectorXd x = *start();
  double travelled = 0.0;
  const auto row = [&] {
    t.rows.push_back({t.time, x(0), x(1), x(2), x(3), 0.5 * x(1) * x(1) + std::cos(x(0) - model_.slope) - std::sin(model_.slope) * travelled});
  };
  row();
  t.reason = "reached the step limit";
  while (limits.max_steps <= 0 || t.steps < limits.max_steps) {
    const analysis::StrideOutcome o = map(x);
    if (!o.ok) {
      t.outcome = "fell";
      t.reason = o.failure;
      break;
    }
    if (limits.max_time > 0 && t.time + o.period > limits.max_time) {
      t.reason = "reached the time limit";
      break;
    }
    t.time += o.period;
    travelled += o.step_length;
    x = o.next;
    ++t.steps;
    row();
    GaitEvent e;
    e.time = t.time;
    e.leg = t.steps % 2;
    e.step = t.steps;
    e.foot_y = travelled;
    t.events.push_back(e);
  }
  t.summary = {{"outcome", t.outcome}, {"reason", t.reason}, {"steps", t.steps}, {"sim_time", t.time}, {"distance", travelled},
               {"walker", source()}, {"model", {{"model", "simplest"}, {"rows", "one per heel strike"}}},
               {"settings", {{"max_steps", limits.max_steps}, {"max_time", limits.max_time}}}};
  return t;
}

}  // namespace

std::unique_ptr<Model> simplest_model(double slope, const std::string& gait, double perturbation, std::string source) {
  if (!(slope > 0.0 && slope < 0.1)) throw std::invalid_argument("slope is " + message_text(slope) + ", expected 0 < slope < 0.1 (rad)");
  if (gait != "long" && gait != "short") throw std::invalid_argument("gait is '" + gait + "', expected \"long\" or \"short\"");
  return std::make_unique<SimplestModel>(slope, gait, perturbation, std::move(source));
}

std::unique_ptr<Model> open(const json& doc, const std::string& source) {
  namespace wj = io::walker_json;
  wj::reject_unknown_keys(doc, {"format", "model", "slope", "gait", "perturbation", "provenance"}, source, "");
  if (doc.contains("format") && doc["format"] != "pdw-walker/1")
    wj::fail(source, "'format' is " + wj::shown(doc["format"]) + ", expected \"pdw-walker/1\"");
  const double slope = wj::number(doc, "slope", source, "");
  if (!(slope > 0.0 && slope < 0.1)) wj::fail(source, "'slope' is " + wj::shown(doc["slope"]) + ", expected 0 < slope < 0.1 [rad]");
  std::string gait = "long";
  if (doc.contains("gait")) {
    if (doc["gait"] != "long" && doc["gait"] != "short") wj::fail(source, "'gait' is " + wj::shown(doc["gait"]) + ", expected \"long\" or \"short\"");
    gait = doc["gait"].get<std::string>();
  }
  const double perturbation = doc.contains("perturbation") ? wj::number(doc, "perturbation", source, "") : 1e-3;
  if (!(std::abs(perturbation) < 1)) wj::fail(source, "'perturbation' is " + wj::shown(doc["perturbation"]) + ", expected -1 < perturbation < 1");
  return simplest_model(slope, gait, perturbation, source);
}

}  // namespace pdw::models::simplest
