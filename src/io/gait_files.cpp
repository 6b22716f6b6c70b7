#include "io/gait_files.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

#include "analysis/verdict.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/output_schema.hpp"
#include "core/number_text.hpp"
#include "io/analysis_settings_json.hpp"
#include "io/json_numbers.hpp"
#include "io/sim_settings_json.hpp"
#include "io/walker_file.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;
namespace key = schema::gait;
namespace column = schema::return_map;

json jacobian_check_json(const analysis::JacobianCheck& c) {
  return {{"finite_difference_step", c.step},
          {"check_step", c.check_step},
          {"max_modulus", json_number(c.max_modulus)},
          {"check_max_modulus", json_number(c.check_max_modulus)},
          {"multiplier_difference", json_number(c.multiplier_difference)},
          {"jacobian_difference", json_number(c.jacobian_difference)},
          {"tolerance", c.tolerance},
          {"reliable", c.reliable},
          {"strides_simulated", c.strides},
          {"failure", c.failure.empty() ? json(nullptr) : json(c.failure)}};
}

void add_fixed_point(json& j, const analysis::GaitAnalysis& r) {
  j[key::fixed_point] = nullptr;
  j["jacobian_check"] = nullptr;
  j[key::floquet_multipliers] = json::array();
  j["floquet_multiplier_pinned"] = json::array();
  j["newton"] = nullptr;
  if (!r.fixed_point) return;
  const auto& f = *r.fixed_point;
  j["newton"] = {{"converged", f.converged},
                 {"iterations", f.iterations},
                 {"residual", json_number(f.residual)},
                 {"strides_simulated", f.strides},
                 {"jacobian", analysis::to_string(f.jacobian_method)},
                 {"cycle_time", json_number(f.cycle_time)},
                 {"finite_difference_steps", json_numbers(f.jacobian_steps)},
                 {"failure", f.converged ? json(nullptr) : json(f.failure)}};
  if (!f.converged) return;
  j[key::fixed_point] = json_vector(f.fixed_point);
  if (r.jacobian_check) j["jacobian_check"] = jacobian_check_json(*r.jacobian_check);
  if (r.multipliers && r.multipliers->ok) {
    j[key::floquet_multipliers] = json_complex(r.multipliers->values);
    j["floquet_multiplier_pinned"] = r.multipliers->pinned;
  }
}

// quotient[s][i]: step s, direction i (null where the stride failed); a plateau per direction.
json roughness_json(const analysis::RoughnessProbe& p) {
  if (!p.ok()) return {{"at", json_vector(p.at)}, {"failure", p.failure}};
  json quotient = json::array();
  for (Eigen::Index s = 0; s < p.quotient.rows(); ++s) {
    json row = json::array();
    for (Eigen::Index i = 0; i < p.quotient.cols(); ++i) row.push_back(json_number(p.quotient(s, i)));
    quotient.push_back(row);
  }
  json plateaus = json::array();
  for (const auto& plateau : p.plateaus)
    plateaus.push_back(plateau.found() ? json{{"from_step", p.steps[plateau.first]},
                                               {"to_step", p.steps[plateau.last]},
                                               {"quotient", plateau.value}}
                                       : json(nullptr));
  return {{"at", json_vector(p.at)}, {"k", p.k},           {"steps", p.steps},      {"quotient", quotient},
          {"plateaus", plateaus},    {"failures", p.failures}, {"failure", nullptr}};
}

// Unnamed coordinates are called x0, x1, ... so the CSV header and the JSON agree.
std::vector<std::string> coordinate_names(const analysis::GaitSeries& s) {
  if (!s.coordinates.empty() || s.sections.empty()) return s.coordinates;
  std::vector<std::string> names;
  for (Eigen::Index i = 0; i < s.sections.front().size(); ++i) {
    char name[24];
    std::snprintf(name, sizeof name, "x%ld", static_cast<long>(i));
    names.emplace_back(name);
  }
  return names;
}

}  // namespace

json walker_gait_source(const std::string& walker_file, const Walker& walker, const SimSettings& sim) {
  return {{"model", "ode_walker"}, {"walker_file", walker_file}, {"walker", walker_to_json(walker)}, {"settings", to_json(sim)}};
}

json simplest_gait_source(const analysis::SimplestWalker& model, const std::string& gait,
                          const Eigen::VectorXd& period_one_gait, double perturbation) {
  return {{"model", "simplest"},
          {"slope", model.slope},
          {"gait", gait},
          {"period_one_gait", std::vector<double>(period_one_gait.data(), period_one_gait.data() + period_one_gait.size())},
          {"start_perturbation", perturbation},
          {"absolute_tolerance", model.absolute_tolerance},
          {"relative_tolerance", model.relative_tolerance}};
}

json kneed_gait_source(const std::string& walker_file, const KneedWalkerFile& file, const kneed::Settings& k) {
  json j = {{"model", "kneed"},
            {"walker_file", walker_file},
            {"mechanism", mechanism_to_json(file.mechanism)},
            {"slope", file.mechanism.slope},
            {"gravity", file.mechanism.gravity},
            {"settings",
             {{"absolute_tolerance", k.absolute_tolerance},
              {"relative_tolerance", k.relative_tolerance},
              {"max_step", k.max_step},
              {"max_stride_time", k.max_stride_time},
              {"min_step_fraction", k.min_step_fraction},
              {"fall_fraction", k.fall_fraction},
              {"ignore_mid_stance_scuff", k.ignore_mid_stance_scuff},
              {"max_impacts", k.max_impacts}}}};
  if (file.genes) j["walker"] = walker_to_json(*file.genes);
  return j;
}

json gait_json(const analysis::GaitAnalysis& r, const json& source) {
  const auto& s = r.series;
  const analysis::PeriodicityVerdict verdict = analysis::judge(r);
  json j;
  j["source"] = source;
  // A walk that did not complete says how it ended (fell, stalled, blew_up, ode_error).
  j["outcome"] = r.outcome == analysis::GaitOutcome::fell ? s.ended : analysis::to_string(r.outcome);
  j["steps"] = s.steps();
  j["fell"] = s.fell;
  j["failure"] = s.fell ? json(s.failure) : json(nullptr);
  j["heel_strike_times"] = json_numbers(s.heel_strike_times);
  j[key::step_periods] = json_numbers(s.step_periods);
  j[key::step_lengths] = json_numbers(s.step_lengths);
  j["energy_lost"] = json_numbers(s.energy_lost);
  j[key::section_coordinates] = coordinate_names(s);
  j["sections"] = json::array();
  for (const auto& x : s.sections) j["sections"].push_back(json_vector(x));
  j[key::period] = r.period > 0 ? json(r.period) : json(nullptr);
  j[key::transient_steps] = r.period > 0 ? json(r.transient_steps) : json(nullptr);
  j["periodic"] = r.outcome == analysis::GaitOutcome::periodic;
  j["noise_floor"] = json_number(r.noise_floor);
  j["tail_spreads"] = json::array();
  for (double v : r.tail_spreads) j["tail_spreads"].push_back(json_number(v));
  j["orbit_period"] = r.orbit_period > 0 ? json(r.orbit_period) : json(nullptr);
  j["near_periodic"] = r.near_periodic;
  add_fixed_point(j, r);
  // null without multipliers; true when exact or checked at a smaller step (jacobian_check)
  j["multipliers_reliable"] = !(r.multipliers && r.multipliers->ok) ? json(nullptr) : json(r.multipliers_reliable());
  j["inconsistency"] = r.inconsistency.empty() ? json(nullptr) : json(r.inconsistency);
  j["roughness"] = r.roughness ? roughness_json(*r.roughness) : json(nullptr);
  j[key::max_floquet_modulus] = r.stability_known ? json_number(r.max_floquet_modulus) : json(nullptr);
  j["stable"] = verdict.stable;
  j["stability_from"] = !r.stability_known ? json(nullptr)
                        : (r.multipliers && r.multipliers->ok) ? json("floquet")
                                                               : json("least_squares");
  const auto& e = r.estimated_multipliers;
  j["estimated_multipliers"] = {{"ok", e.ok},
                                {"values", json_complex(e.values)},
                                {"samples", e.samples},
                                {"rank", e.rank},
                                {"failure", e.ok ? json(nullptr) : json(e.failure)}};
  j["cost_of_transport"] = json_number(r.cost_of_transport);
  j["mean_energy_lost_per_step"] = json_number(r.mean_energy_lost_per_step);
  j["speed"] = json_number(r.speed);
  j["verdict"] = {{"periodic_and_stable", verdict.periodic_and_stable()}, {"reasons", verdict.reasons}};
  j["analysis_settings"] = io::analysis_settings_json(r.settings);
  return j;
}

std::string return_map_csv(const analysis::GaitAnalysis& r) {
  // append() rather than operator+ chains: g++ 12 raises a false -Wrestrict on the latter.
  std::string out = "n";
  out.append(",").append(column::transient).append(",").append(column::period_n).append(",").append(column::period_n1);
  for (const auto& c : coordinate_names(r.series))
    out.append(",").append(c).append(column::at_n).append(",").append(c).append(column::at_n1);
  out.append("\n");
  for (const auto& row : r.return_map) {
    out.append(std::to_string(row.n)).append(row.transient ? ",1," : ",0,");
    out.append(exact_text(row.period_n)).append(",").append(exact_text(row.period_n1));
    for (Eigen::Index i = 0; i < row.x_n.size(); ++i)
      out.append(",").append(exact_text(row.x_n(i))).append(",").append(exact_text(row.x_n1(i)));
    out.append("\n");
  }
  return out;
}

std::string roughness_table(const analysis::RoughnessProbe& p, const std::vector<std::string>& coordinates) {
  if (!p.ok()) return std::string("roughness: ").append(p.failure).append("\n");
  // snprintf into fixed-width cells (g++ 12 raises a false -Wrestrict on string operator+ chains).
  char cell[64];
  std::string out = "roughness of the stride map: |P(x + h e_i) - P(x)|_inf / h (a smooth map reads the same down a column)\n";
  std::snprintf(cell, sizeof cell, "%9s", "h");
  out.append(cell);
  for (Eigen::Index i = 0; i < p.quotient.cols(); ++i) {
    if (i < static_cast<Eigen::Index>(coordinates.size()))
      std::snprintf(cell, sizeof cell, " %17s", coordinates[i].c_str());
    else
      std::snprintf(cell, sizeof cell, " %16s%ld", "x", static_cast<long>(i));
    out.append(cell);
  }
  out.append("\n");
  for (Eigen::Index s = 0; s < p.quotient.rows(); ++s) {
    std::snprintf(cell, sizeof cell, "%9.2e", p.steps[s]);
    out.append(cell);
    for (Eigen::Index i = 0; i < p.quotient.cols(); ++i) {
      std::snprintf(cell, sizeof cell, " %17.5g", p.quotient(s, i));
      out.append(cell);
    }
    out.append("\n");
  }
  std::snprintf(cell, sizeof cell, "%9s", "plateau");
  out.append(cell);
  for (const auto& plateau : p.plateaus) {
    char range[40] = "none";
    if (plateau.found()) std::snprintf(range, sizeof range, "%.0e..%.0e", p.steps[plateau.first], p.steps[plateau.last]);
    std::snprintf(cell, sizeof cell, " %17s", range);
    out.append(cell);
  }
  out.append("\n");
  for (const auto& f : p.failures) out.append("failed stride: ").append(f).append("\n");
  return out;
}

void write_gait_files(const std::filesystem::path& dir, const analysis::GaitAnalysis& report, const json& source) {
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::gait_json, gait_json(report, source).dump(2) + "\n");
  write_file_atomically(dir / schema::file::return_map_csv, return_map_csv(report));
}

}  // namespace pdw::io
