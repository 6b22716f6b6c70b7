#include "io/certificate_json.hpp"

#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/json_numbers.hpp"
#include "io/output_schema.hpp"

namespace pdw::io {
namespace {

nlohmann::json period(int k) { return k > 0 ? nlohmann::json(k) : nlohmann::json(nullptr); }

nlohmann::json failed_check(const evolve::Certificate& c) {
  const evolve::CertificateCheck* f = c.first_failure();
  return f ? nlohmann::json(f->name) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json certificate_summary_json(const evolve::Certificate& c) {
  return {{"certified", c.certified},
          {"failed_check", failed_check(c)},
          {"verdict", c.verdict_line()},
          {"period", period(c.period)},
          {"max_multiplier", json_number(c.max_multiplier)},
          {"exact_period", period(c.exact_period)},
          {"exact_max_multiplier", json_number(c.exact_max_multiplier)}};
}

namespace {

nlohmann::json checks_json(const std::vector<evolve::CertificateCheck>& checks) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& k : checks) out.push_back({{"name", k.name}, {"passed", k.passed}, {"detail", k.detail}});
  return out;
}

// A walker of one model only: its walk, the Jacobian check (the verdict at another difference
// step, for a model without an exact Jacobian), the tighter settings' walk, and the checks that do
// not apply with why.
nlohmann::json exact_only_json(const evolve::Certificate& c) {
  nlohmann::json not_applicable = nlohmann::json::array();
  for (const auto& k : c.not_applicable) not_applicable.push_back({{"name", k.name}, {"why", k.detail}});
  const evolve::CertifySettings& s = c.settings;
  nlohmann::json out = {{"certified", c.certified},
          {"failed_check", failed_check(c)},
          {"verdict", c.verdict_line()},
          {"models", {c.only_model}},
          {"checks", checks_json(c.checks)},
          {"not_applicable", not_applicable},
          {"exact",
           {{"period", period(c.exact_period)},
            {"transient_steps", c.transient_steps >= 0 ? nlohmann::json(c.transient_steps) : nlohmann::json(nullptr)},
            {"max_multiplier", json_number(c.exact_max_multiplier)}}},
          {"jacobian", {{"step", s.jacobian_step}, {"max_abs", json_number(c.jacobian_norm)}, {"difference", json_number(c.jacobian_difference)}}},
          {"tolerances",
           {{"factor", s.tolerance_factor},
            {"max_step_factor", s.max_step_factor},
            {"period", period(c.tight_period)},
            {"max_multiplier", json_number(c.tight_max_multiplier)},
            {"fixed_point_distance", json_number(c.tight_fixed_point_distance)}}},
          {"settings",
           {{"steps", s.steps},
            {"jacobian_step", s.jacobian_step},
            {"jacobian_tolerance", s.jacobian_tolerance},
            {"tolerance_factor", s.tolerance_factor},
            {"max_step_factor", s.max_step_factor}}}};
  for (const auto& k : c.checks)
    if (k.name == "fd_step")
      out["fd_step"] = {{"factor", s.fd_step_factor}, {"period", period(c.fd_step_period)},
                        {"max_multiplier", json_number(c.fd_step_max_multiplier)}};
  return out;
}

}  // namespace

nlohmann::json certificate_json(const evolve::Certificate& c) {
  if (c.exact_only) return exact_only_json(c);
  const nlohmann::json checks = checks_json(c.checks);
  const evolve::CertifySettings& s = c.settings;
  return {{"certified", c.certified},
          {"failed_check", failed_check(c)},
          {"verdict", c.verdict_line()},
          {"checks", checks},
          {"ode",
           {{"period", period(c.period)},
            {"transient_steps", c.transient_steps >= 0 ? nlohmann::json(c.transient_steps) : nlohmann::json(nullptr)},
            {"max_multiplier", json_number(c.max_multiplier)},
            {"multipliers_reliable", c.multipliers_reliable}}},
          {"exact",
           {{"period", period(c.exact_period)},
            {"max_multiplier", json_number(c.exact_max_multiplier)},
            {"fixed_point_distance", json_number(c.fixed_point_distance)}}},
          {"dt", {{"dt", s.sim.dt * s.dt_factor}, {"period", period(c.dt_period)}, {"max_multiplier", json_number(c.dt_max_multiplier)}}},
          {"fd_step",
           {{"factor", s.fd_step_factor}, {"period", period(c.fd_step_period)}, {"max_multiplier", json_number(c.fd_step_max_multiplier)}}},
          {"settings",
           {{"steps", s.steps},
            {"dt", s.sim.dt},
            {"multiplier_tolerance", s.multiplier_tolerance},
            {"fixed_point_tolerance", s.fixed_point_tolerance},
            {"dt_factor", s.dt_factor},
            {"fd_step_factor", s.fd_step_factor}}}};
}

void write_certificate(const std::filesystem::path& dir, const evolve::Certificate& certificate) {
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::certificate_json, certificate_json(certificate).dump(2) + "\n");
}

}  // namespace pdw::io
