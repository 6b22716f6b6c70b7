#include "models/legged_trajectory.hpp"

#include "evolve/walker_stride_map.hpp"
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
  if (settings.section_samples) {
    // After the columns as they always were (what the plots read): the section counter and the
    // full planar state by role, stance leg first, as the stride maps take it.
    t.columns.push_back("heel_strikes");
    for (const auto& c : evolve::walker_section_coordinates(evolve::WalkerCoordinates::full_state)) t.columns.push_back(c);
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
      const Sample& s = r.samples[i];
      const int st = s.stance_leg, sw = 1 - st;
      for (double v : {static_cast<double>(s.heel_strikes), s.thigh_angle[st], s.knee[st], s.thigh_angle[sw], s.knee[sw],
                       s.thigh_rate[st], s.knee_rate[st], s.thigh_rate[sw], s.knee_rate[sw]})
        t.rows[i].push_back(v);
    }
  }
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
  sim.section_samples = limits.section_rows;
  return sim;
}

}  // namespace pdw::models
