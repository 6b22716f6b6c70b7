#include "models/legged_trajectory.hpp"

#include "io/sim_settings_json.hpp"

namespace pdw::models {

Trajectory legged_trajectory(SimResult r, nlohmann::json walker, nlohmann::json model, const SimSettings& settings) {
  Trajectory t;
  t.outcome = std::string(to_string(r.outcome));
  t.reason = r.reason;
  t.steps = r.steps;
  t.time = r.sim_time;
  t.columns = {"t",         "hip_x",      "hip_y", "hip_z",      "hip_vx",     "hip_vy",       "hip_vz",
               "hip_angle", "hip_rate",   "knee0", "knee0_rate", "knee1",      "knee1_rate",   "thigh0_angle",
               "thigh1_angle", "contact0", "contact1", "energy"};
  t.rows.reserve(r.samples.size());
  for (const Sample& s : r.samples)
    t.rows.push_back({s.time, s.hip[0], s.hip[1], s.hip[2], s.hip_velocity[0], s.hip_velocity[1], s.hip_velocity[2],
                      s.hip_angle, s.hip_rate, s.knee[0], s.knee_rate[0], s.knee[1], s.knee_rate[1], s.thigh_angle[0],
                      s.thigh_angle[1], s.foot_contact[0] ? 1.0 : 0.0, s.foot_contact[1] ? 1.0 : 0.0, s.energy});
  t.summary = io::summary_json(r);
  t.summary["walker"] = std::move(walker);
  t.summary["model"] = std::move(model);
  t.summary["settings"] = io::to_json(settings);
  t.events = std::move(r.events);
  t.frames = std::move(r.scenes);
  return t;
}

SimSettings with_limits(SimSettings sim, const SimulationLimits& limits) {
  sim.max_steps = limits.max_steps;
  sim.max_time = limits.max_time;
  sim.sample_interval = limits.sample_interval;
  sim.scene_interval = limits.frame_interval;
  return sim;
}

}  // namespace pdw::models
