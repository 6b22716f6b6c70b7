#pragma once
// What every walking model offers: the one header the commands (simulate, analyse, sweep, basin),
// the renderer, Python and searches need to know of a model.  A model is opened from a walker file
// (models/registry.hpp), each in its own folder (src/models/<name>/); it knows its parameters, its
// Poincaré section, its stride map (with the exact Jacobian where it has one) and its family in the
// slope, and it simulates itself into a trajectory that can be plotted and drawn.
//
// Two parts.  What a model *is* (name, parameters, section, start, maps, trajectory): every model
// implements it.  What the commands echo into their outputs and tune (the walk `pdw analyse`
// analyses, the start of a sweep, numerical defaults): the base class gives defaults that any
// model with a stride map meets, and the models that were there before the interface override them
// so that their outputs stay as they were.
//
// Plain values, no files: a model is built from a walker file's parsed JSON by the registry.

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/gait_sensitivity.hpp"
#include "analysis/gait_series.hpp"
#include "analysis/settings.hpp"
#include "analysis/stride_map.hpp"
#include "analysis/stride_map_family.hpp"
#include "core/scene.hpp"
#include "evolve/sweep_models.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::models {

// A physical parameter as the walker file gives it.
struct Parameter {
  std::string name;     // the file's key, e.g. "spoke_length", "mechanism.thigh.length"
  double value = 0.0;
  std::string unit;     // "m", "kg", "rad", "m/s^2", "" (dimensionless, or the model's own units)
  std::string meaning;  // one line
};

// When a simulation stops and what it records.
struct SimulationLimits {
  int max_steps = 0;             // impacts (heel strikes) to walk; 0 = no limit
  double max_time = 0.0;         // simulated time; 0 = no limit (not both 0)
  double sample_interval = 0.0;  // between trajectory rows; 0 = no rows
  double frame_interval = 0.0;   // between drawn frames (Trajectory::frames); 0 = none
  // Legged walkers: also a row at each Poincare section (just after a heel strike's impact), and
  // after the usual columns a heel_strikes counter and the section state by role (stance_thigh,
  // ..., swing_knee_rate), so that `pdw analyse --trajectory` finds the model's own sections.
  bool section_rows = false;
};

// A simulated walk: named columns sampled in time (for plots and trajectory.csv), the events
// (events.csv), every body's pose at each frame (for drawing), and how it ended.
struct Trajectory {
  std::string outcome = "walking";        // sim/outcome.hpp's words: walking, fell, stalled, blew_up, ode_error
  std::string reason;                     // in words
  int steps = 0;                          // impacts (heel strikes)
  double time = 0.0;                      // simulated
  std::vector<std::string> columns;       // "t" first; every model has an "energy" column [the model's energy unit]
  std::vector<std::vector<double>> rows;  // one per sample, one value per column
  std::vector<GaitEvent> events;          // heel strikes (a rimless wheel's spoke strikes), knee strikes, toe-offs
  std::vector<SceneSnapshot> frames;      // at multiples of frame_interval
  nlohmann::json summary;                 // summary.json's walk, walker, model and settings
};

// The walk `pdw analyse` analyses, with the stride map its analysis restarts from sections.
struct Walk {
  analysis::GaitSeries series;
  analysis::StrideMap map;
  std::optional<analysis::StrideMap> exact;  // the same map filling its exact Jacobian
  nlohmann::json source;                     // gait.json's "source"
  std::vector<std::string> notes;            // what the user should hear about the walk
};

// Tighter numerical settings, for a verdict that must survive them (pdw certify): the integration
// tolerances × tolerance_factor and the largest integration step (the time step, for a model that
// steps at a fixed one) × step_factor.  A setting a model does not have is left alone.
struct Tightening {
  double tolerance_factor = 0.01;
  double step_factor = 0.5;
};

// "tolerances 1e-12, max step 0.05": an error-controlled integrator's settings in words
// (numerical_settings() of the models that integrate with one).
std::string integrator_settings(double absolute_tolerance, double relative_tolerance, double max_step);
// The same for a settings value with those three members, and those members tightened.
template <class Settings>
std::string integrator_settings(const Settings& s) {
  return integrator_settings(s.absolute_tolerance, s.relative_tolerance, s.max_step);
}
template <class Settings>
void tighten_integrator(Settings& s, const Tightening& t) {
  s.absolute_tolerance *= t.tolerance_factor;
  s.relative_tolerance *= t.tolerance_factor;
  s.max_step *= t.step_factor;
}

class Model {
 public:
  virtual ~Model() = default;

  // ---- What a model is.
  virtual std::string name() const = 0;               // the registry's name: "rimless_wheel", "mechanism", ...
  virtual std::vector<Parameter> parameters() const = 0;
  virtual double slope() const = 0;                   // γ [rad], the file's
  virtual std::vector<std::string> section_coordinates() const = 0;
  // The section state the file starts from.  None when the walk starts off the section: a gene
  // walker starts from rest in double support (the paper's section 4), its first section comes
  // from its first heel strike.
  virtual std::optional<Eigen::VectorXd> start() const = 0;
  virtual analysis::StrideMap stride_map() const = 0;  // at slope()
  // The family in the slope; its `differentiated` maps are set when the model has an exact
  // Jacobian (then stride_map() at slope() is one of them too, or a twin without it).
  virtual analysis::StrideMapFamily family() const = 0;
  bool has_exact_jacobian() const { return static_cast<bool>(family().differentiated); }
  virtual Trajectory simulate(const SimulationLimits& limits) const = 0;
  // The same model at tighter numerical settings (every model integrates with some tolerance or
  // time step), and its settings in words: "tolerances 1e-12, max step 0.05", "dt 0.001".
  virtual std::unique_ptr<Model> tightened(const Tightening& tightening) const = 0;
  virtual std::string numerical_settings() const = 0;
  // The walker file's warnings (genes outside the paper's ranges, when allowed).
  virtual std::vector<std::string> warnings() const { return {}; }
  // The gene walker the model was opened from (its θ gene and push are what `pdw basin` varies),
  // or none.
  virtual std::optional<Walker> genes() const { return std::nullopt; }
  // The exact step-down of `height` (the next foot lands that much lower, the ground stays there)
  // as the steps it changes (analysis/gait_sensitivity.hpp), for a model whose section can take
  // it; none otherwise (`pdw measure` then takes one step on a steeper slope instead).
  virtual std::optional<analysis::Disturbance> step_down(double /*height*/) const { return std::nullopt; }

  // The trajectory's frames as the renderer's clip at `fps`: the trajectory must have been
  // simulated with frame_interval = 1 / fps.  Throws std::invalid_argument otherwise.
  SceneClip scene_clip(const Trajectory& trajectory, double fps) const;

  // ---- What the commands echo and tune.
  // What gait.json's and sweep.json's "source" say of the model and its file.
  virtual nlohmann::json source() const = 0;
  // `steps` steps from start() by the stride map (throws std::logic_error without a start).
  virtual Walk walk(int steps) const;
  virtual analysis::AnalysisSettings analysis_defaults() const { return {}; }
  // What `pdw sweep` sweeps: family(), the orbit solved for at `start_slope` from the walk of
  // `walk_steps` steps there (and at `first_slope` for the brute force), the section's names, the
  // exact model's numerical defaults.  Throws analysis::NoOrbitAtStart.
  virtual evolve::SweepModel sweep_model(double start_slope, double first_slope, int walk_steps) const;
  // sweep.json's "source": source() with start_slope, walk_steps and the Jacobian.
  virtual nlohmann::json sweep_source(double start_slope, int walk_steps) const;
  // The slopes the model takes, for a sweep's grid: |γ| < 1.5 unless the model says otherwise.
  virtual bool takes_slope(double slope) const;
  virtual std::string slope_range() const { return "|slope| < 1.5 rad"; }
};

}  // namespace pdw::models
