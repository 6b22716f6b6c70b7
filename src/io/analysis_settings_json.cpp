#include "io/analysis_settings_json.hpp"

namespace pdw::io {

using nlohmann::json;

json analysis_settings_json(const analysis::AnalysisSettings& s) {
  return {{"max_period", s.max_period},
          {"tail_steps", s.tail_steps},
          {"periodicity_tolerance", s.periodicity_tolerance},
          {"transient_tolerance", s.transient_tolerance},
          {"finite_difference_step", s.finite_difference_step},
          {"central_differences", s.central_differences},
          {"check_jacobian", s.check_jacobian},
          {"jacobian_check_factor", s.jacobian_check_factor},
          {"jacobian_check_tolerance", s.jacobian_check_tolerance},
          {"newton_max_iterations", s.newton_max_iterations},
          {"finite_difference_retries", s.finite_difference_retries},
          {"newton_tolerance", s.newton_tolerance},
          {"near_periodic_factor", s.near_periodic_factor},
          {"constraint_multiplier_tolerance", s.constraint_multiplier_tolerance},
          {"lsq_noise_factor", s.lsq_noise_factor},
          {"lsq_max_pairs", s.lsq_max_pairs},
          {"lsq_rank_tolerance", s.lsq_rank_tolerance},
          {"probe_roughness", s.probe_roughness},
          {"roughness_min_step", s.roughness_min_step},
          {"roughness_max_step", s.roughness_max_step},
          {"roughness_steps_per_decade", s.roughness_steps_per_decade}};
}

}  // namespace pdw::io
