#include "io/sim_settings_json.hpp"

namespace pdw::io {

nlohmann::json to_json(const SimSettings& s) {
  nlohmann::json j = {{"dt", s.dt},
          {"max_time", s.max_time},
          {"max_steps", s.max_steps},
          {"locate_impacts", s.locate_impacts},
          {"align_steps_to_impacts", s.align_steps_to_impacts},
          {"impact_steps", s.impact_steps},
          {"persistent_contacts", s.persistent_contacts},
          {"coulomb_friction", s.coulomb_friction},
          {"fall_fraction", s.fall_fraction},
          {"hip_rise_limit", s.hip_rise_limit},
          {"stall_time", s.stall_time},
          {"min_step_fraction", s.min_step_fraction},
          {"box_contact_is_fall", s.box_contact_is_fall},
          {"sample_interval", s.sample_interval},
          {"scene_interval", s.scene_interval}};
  if (s.section_samples) j["section_samples"] = true;  // absent, as before the option, when off
  return j;
}

nlohmann::json summary_json(const SimResult& r) {
  auto vec3 = [](const double* v) { return nlohmann::json::array({v[0], v[1], v[2]}); };
  return {{"outcome", std::string(to_string(r.outcome))},
          {"reason", r.reason},
          {"steps", r.steps},
          {"sim_time", r.sim_time},
          {"distance", r.distance},
          {"lateral", r.lateral},
          {"hip_dz_max", r.hip_dz_max},
          {"hip_dz_mean", r.hip_dz_mean},
          {"hip_start", vec3(r.hip_start)},
          {"hip_end", vec3(r.hip_end)}};
}

}  // namespace pdw::io
