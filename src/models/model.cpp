#include "models/model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/sweep.hpp"
#include "core/number_text.hpp"

namespace pdw::models {

std::string integrator_settings(double absolute_tolerance, double relative_tolerance, double max_step) {
  const std::string tolerances = absolute_tolerance == relative_tolerance
                                     ? significant_text(absolute_tolerance, 3)
                                     : significant_text(absolute_tolerance, 3) + " (absolute), " +
                                           significant_text(relative_tolerance, 3) + " (relative)";
  return "tolerances " + tolerances + ", max step " + significant_text(max_step, 3);
}

SceneClip Model::scene_clip(const Trajectory& t, double fps) const {
  if (!(fps > 0)) throw std::invalid_argument("scene_clip: fps is " + message_text(fps) + ", expected > 0");
  if (t.frames.empty()) throw std::invalid_argument("scene_clip: the trajectory has no frames (simulate it with frame_interval = 1 / fps)");
  if (t.frames.size() > 1 && std::abs((t.frames[1].time - t.frames[0].time) * fps - 1.0) > 1e-9)
    throw std::invalid_argument("scene_clip: the trajectory's frames are not 1 / fps apart");
  SceneClip clip;
  clip.slope = slope();
  clip.fps = fps;
  clip.frames = t.frames;
  for (const auto& e : t.events) clip.events.push_back({e.kind, e.time, e.leg});
  return clip;
}

Walk Model::walk(int steps) const {
  const std::optional<Eigen::VectorXd> x = start();
  if (!x) throw std::logic_error("model " + name() + " starts off its section: it must give its own walk()");
  Walk w;
  w.map = stride_map();
  w.series = analysis::iterate_stride_map(w.map, *x, steps, section_coordinates());
  if (has_exact_jacobian()) w.exact = family().differentiated(slope());
  w.source = source();
  return w;
}

evolve::SweepModel Model::sweep_model(double start_slope, double first_slope, int walk_steps) const {
  const std::optional<Eigen::VectorXd> x = start();
  if (!x) throw std::logic_error("model " + name() + " starts off its section: it must give its own sweep_model()");
  evolve::SweepModel m;
  m.family = family();
  std::string failure;
  // The walk's last section at `slope`, or empty with `failure` saying why.
  const auto settled = [&](double slope) -> Eigen::VectorXd {
    const analysis::GaitSeries s = analysis::iterate_stride_map(m.family.at(slope), *x, walk_steps, section_coordinates());
    if (s.steps() >= walk_steps) return s.sections.back();
    std::ostringstream why;
    why << "the walker falls at slope " << slope << " after " << s.steps() << " of " << walk_steps << " steps from its start ("
        << s.failure << ")";
    failure = why.str();
    return {};
  };
  m.start.slope = start_slope;
  m.start.orbit_guess = settled(start_slope);
  if (m.start.orbit_guess.size() == 0) throw analysis::NoOrbitAtStart(failure + ": no orbit to start from");
  m.start.walk_start = first_slope == start_slope ? m.start.orbit_guess : settled(first_slope);
  m.start.walk_failure = failure;
  m.coordinates = section_coordinates();
  m.defaults = {.newton_tolerance = 1e-10, .fd_step = 1e-6, .slope_difference_step = 1e-6, .periodicity_tolerance = 1e-8,
                .transient = 200, .kept = 48, .constraint_multiplier_tolerance = std::nullopt, .slope_tolerance = std::nullopt};
  return m;
}

nlohmann::json Model::sweep_source(double start_slope, int walk_steps) const {
  nlohmann::json s = source();
  s["start_slope"] = start_slope;
  s["walk_steps"] = walk_steps;
  s["jacobian"] = has_exact_jacobian() ? "exact" : "finite_differences";
  return s;
}

bool Model::takes_slope(double slope) const { return slope > -1.5 && slope < 1.5; }

}  // namespace pdw::models
