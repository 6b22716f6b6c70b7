#include "commands/analyse_data.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/data_table.hpp"
#include "analysis/trajectory_sections.hpp"
#include "commands/failure.hpp"
#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/data_table_file.hpp"
#include "io/gait_files.hpp"
#include "io/json_numbers.hpp"
#include "io/output_schema.hpp"

namespace pdw::commands {
namespace {

using nlohmann::json;

// The sample interval of a trajectory, or none with `why` saying where the samples are not
// equally spaced: Rosenstein's method needs equally spaced samples.
std::optional<double> sample_interval(const analysis::DataTable& t, std::string& why) {
  const int tc = t.time_column();
  if (tc < 0) return 1.0;  // one time unit a sample
  const double dt = (t.at(t.rows() - 1, tc) - t.at(0, tc)) / static_cast<double>(t.rows() - 1);
  for (std::size_t r = 1; r < t.rows(); ++r) {
    const double step = t.at(r, tc) - t.at(r - 1, tc);
    if (std::abs(step - dt) > 1e-6 * dt + 1e-12 * std::abs(t.at(r, tc))) {
      why = t.source + ": " + t.where(r) + ": samples " + exact_text(step) + " apart, the mean is " + exact_text(dt) +
            ": the Lyapunov exponent needs equally spaced samples (resample first)";
      return std::nullopt;
    }
  }
  return dt;
}

// With sections (`stride_time` known) unequally spaced samples cost the exponent only, which then
// says why; without, the exponent is all that was asked for and the trajectory is refused.
analysis::LyapunovEstimate trajectory_exponent(const analysis::DataTable& t, const AnalyseDataRequest& r,
                                               double stride_time, bool has_sections) {
  std::string why;
  const std::optional<double> dt = sample_interval(t, why);
  if (!dt) {
    if (!has_sections) throw std::invalid_argument(why);
    analysis::LyapunovEstimate none;
    none.failure = why;
    return none;
  }
  const auto use = r.embed.empty() ? analysis::state_columns(t, r.columns) : analysis::state_columns(t, {r.embed});
  std::vector<std::vector<double>> columns(use.size());
  for (std::size_t i = 0; i < use.size(); ++i)
    for (std::size_t row = 0; row < t.rows(); ++row) columns[i].push_back(t.at(row, use[i]));
  return analysis::largest_lyapunov_exponent(columns, *dt, r.lyapunov, stride_time);
}

double mean_step(const analysis::GaitSeries& s) {
  if (s.step_periods.empty()) return NAN;
  double sum = 0.0;
  for (double p : s.step_periods) sum += p;
  return sum / static_cast<double>(s.step_periods.size());
}

json interval_pairs(const std::vector<double>& lo, const std::vector<double>& hi) {
  json out = json::array();
  for (std::size_t i = 0; i < lo.size(); ++i) out.push_back({io::json_number(lo[i]), io::json_number(hi[i])});
  return out;
}

}  // namespace

json lyapunov_json(const analysis::LyapunovEstimate& e) {
  return {{"ok", e.ok},
          {"failure", e.ok ? json(nullptr) : json(e.failure)},
          {"method", "Rosenstein et al. 1993: mean log divergence of nearest neighbours outside a Theiler window"},
          {"exponent_per_time_unit", io::json_number(e.exponent)},
          {"sample_interval", e.sample_interval},
          {"points", e.points},
          {"embedding_dimension", e.dimension},
          {"embedding_delay_samples", e.delay},
          {"embedding", e.delay > 0 ? "delay" : "state"},
          {"dimension_from", e.dimension_from_data ? "false_nearest_neighbours" : e.delay > 0 ? "given" : "state columns"},
          {"delay_from", e.delay_from_data ? "average_mutual_information" : e.delay > 0 ? "given" : "none"},
          {"mutual_information", io::json_numbers(e.mutual_information)},
          {"false_neighbour_fractions", io::json_numbers(e.false_neighbour_fractions)},
          {"theiler_window_samples", e.theiler_window},
          {"linear_region_samples", {e.region.first, e.region.last}},
          {"divergence", io::json_numbers(e.divergence)},
          {"stride_time", io::json_number(e.stride_time)},
          {"short_term_per_stride", io::json_number(e.short_term)},
          {"long_term_per_stride", io::json_number(e.long_term)}};
}

json data_gait_json(const analysis::DataAnalysis& d, const json& source, const analysis::LyapunovEstimate* lyapunov) {
  json j = io::gait_json(d.gait, source);
  const auto& f = d.multipliers;
  const auto& e = d.multipliers_from_transient ? d.transient_multipliers : f.estimate;
  j["noise_floor"] = io::json_number(d.noise_floor);
  j["noise_floor_from"] = "data: RMS scatter of the last quarter of the sections about their phase means";
  j["tolerance_from_data"] = d.tolerance_from_data;
  // From the transient's decay, the fit's reference is the last section (the converged state).
  j["fixed_point"] = !e.ok ? json(nullptr) : io::json_vector(d.multipliers_from_transient ? d.gait.series.sections.back() : f.fixed_point);
  j["floquet_multipliers"] = e.ok ? io::json_complex(e.values) : json::array();
  j["floquet_multiplier_pinned"] = json(std::vector<bool>(e.ok ? e.values.size() : 0, false));
  j["floquet_multipliers_estimated"] = true;
  j["stability_from"] = d.gait.stability_known ? json("least_squares_estimate") : json(nullptr);
  j["multiplier_estimate"] = {
      {"ok", e.ok},
      {"failure", e.ok ? json(nullptr) : json(e.failure)},
      {"method", d.multipliers_from_transient
                     ? "least squares on the decay of the transient (noise-free data; no bootstrap interval)"
                     : "least squares on S(k+1) - S* = J (S(k) - S*) over the strides after the transient"},
      {"strides", e.samples},
      {"strides_needed", f.pairs_needed},
      {"first_section", f.first},
      {"period", f.period},
      {"rank", e.rank},
      {"confidence", f.confidence},
      {"bootstrap_samples", f.bootstrap_samples},
      {"modulus_intervals", interval_pairs(f.modulus_low, f.modulus_high)},
      {"max_modulus_interval", {io::json_number(f.max_modulus_low), io::json_number(f.max_modulus_high)}},
      {"instrumental_multipliers", io::json_complex(f.instrumental_values)},
      {"instrumental_max_modulus_interval", {io::json_number(f.instrumental_low), io::json_number(f.instrumental_high)}},
      {"deviation_rms", io::json_number(f.deviation_scale)},
      {"residual_rms", io::json_number(f.residual_scale)},
      {"bias_warning", f.bias_warning.empty() ? json(nullptr) : json(f.bias_warning)}};
  j["stable"] = d.verdict.stable;
  j["verdict"] = {{"periodic_and_stable", d.verdict.periodic_and_stable()}, {"reasons", d.verdict.reasons}};
  j["largest_lyapunov_exponent"] = lyapunov ? lyapunov_json(*lyapunov) : json(nullptr);
  return j;
}

AnalyseDataResult analyse_data(const AnalyseDataRequest& r) {
  if (r.data.empty() == r.trajectory.empty()) bad_request("pdw analyse: give one of " + field("data") + " FILE or " + field("trajectory") + " FILE");
  if (!r.event.empty() && r.trajectory.empty()) bad_request("pdw analyse: " + field("event") + " needs " + field("trajectory") + " FILE");
  if (!r.embed.empty() && r.trajectory.empty()) bad_request("pdw analyse: " + field("embed") + " needs " + field("trajectory") + " FILE");
  analysis::DataAnalysisSettings settings;
  settings.tolerance = r.tolerance;
  settings.fit.bootstrap_samples = r.bootstrap_samples;
  settings.fit.seed = r.seed;
  AnalyseDataResult result;
  const bool trajectory = !r.trajectory.empty();
  const auto table = io::read_data_table(trajectory ? r.trajectory : r.data);
  json source = {{"model", trajectory ? "trajectory" : "sections"}, {"file", table.source}, {"rows", table.rows()}};
  if (trajectory) source["event"] = r.event.empty() ? json(nullptr) : json(r.event);
  std::optional<analysis::GaitSeries> series;
  if (!trajectory) series = analysis::series_from_table(table, r.columns);
  else if (!r.event.empty()) series = analysis::sections_from_trajectory(table, analysis::parse_section_event(r.event), r.columns);
  if (series) {
    if (const int needed = analysis::sections_needed(*series, settings); static_cast<int>(series->sections.size()) < needed)
      bad_request(table.source + ": " + std::to_string(series->sections.size()) + " sections; the analysis needs at least " +
                  std::to_string(needed) + " (" + std::to_string(settings.fit.pairs_per_dimension) +
                  " stride pairs per coordinate for the least-squares fit of a " +
                  std::to_string(series->sections.front().size()) + "-coordinate map, and one)");
    result.sections = analysis::analyse_sections(*series, settings);
    const auto& e = result.sections->multipliers.estimate;
    if (result.sections->gait.outcome == analysis::GaitOutcome::periodic && !e.ok && !result.sections->multipliers_from_transient &&
        e.samples < result.sections->multipliers.pairs_needed)
      // The file is long enough; what is left after the transient is not: the work fails (exit 1).
      unsuccessful(table.source + ": the sections settle only after section " +
                   std::to_string(result.sections->gait.transient_steps) + " of " + std::to_string(series->sections.size()) +
                   ": " + e.failure + "; nor from the decay of the transient: " + result.sections->transient_multipliers.failure);
    result.verdict = result.sections->verdict;
  }
  if (trajectory) {
    if (!series) analysis::check_analysable(table, analysis::state_columns(table, r.columns));
    result.lyapunov = trajectory_exponent(table, r, series ? mean_step(*series) : NAN, series.has_value());
  }
  if (result.sections) {
    result.gait = data_gait_json(*result.sections, source, result.lyapunov ? &*result.lyapunov : nullptr);
  } else {
    result.gait = {{"source", source}, {"largest_lyapunov_exponent", lyapunov_json(*result.lyapunov)}};
    result.verdict.reasons.push_back("no sections: a trajectory without a section event gets the Lyapunov exponent alone");
  }
  if (!r.out.empty()) {
    namespace file = io::schema::file;
    std::filesystem::create_directories(r.out);
    io::write_file_atomically(r.out / file::gait_json, result.gait.dump(2) + "\n");
    result.written.push_back(r.out / file::gait_json);
    if (result.sections) {
      io::write_file_atomically(r.out / file::return_map_csv, io::return_map_csv(result.sections->gait));
      result.written.push_back(r.out / file::return_map_csv);
    }
  }
  return result;
}

}  // namespace pdw::commands
