#pragma once
// The files `pdw sweep --out DIR` writes, from an analysis::SweepResult (analysis/sweep.hpp):
//   sweep.json  source, settings, section_coordinates, slopes, branches (each point: slope,
//               fixed_point, orbit, step_periods, multipliers [re, im], pinned, max_modulus,
//               stable, residual), bifurcations [{kind, slope, period_before, period_after,
//               slope_bracket, multiplier, branch, fixed_point,
//               step_periods}], brute_force (transient_steps,
//               kept_steps, fell_at, failure, samples [{slope, period, sections, step_periods}]),
//               warnings, notes, strides
//   sweep.csv   kind,branch,period,slope,step,stable,max_modulus,step_period,<coordinates>
//               one row per orbit point of every branch point (kind "branch", step = its place
//               in the cycle) and per kept section of the brute-force walk (kind "brute_force",
//               period = the period detected at that slope, 0 for none)
// Read by name by `pdw plot` (render/plot/sweep_summary.hpp): keep the keys and columns.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/sweep.hpp"
#include "io/slope_range.hpp"

namespace pdw::io {

struct SweepContext {
  nlohmann::json source;                      // the model and walker swept
  nlohmann::json slopes;                      // the slopes as given (spec, count, first, last, step)
  std::vector<std::string> coordinates;       // section coordinate names
  std::vector<std::string> warnings;          // caveats the reader must see (noisy model, ...)
};

nlohmann::json sweep_settings_json(const analysis::SweepSettings& settings);

nlohmann::json sweep_json(const analysis::SweepResult& result, const analysis::SweepSettings& settings,
                          const SweepContext& context);

std::string sweep_csv(const analysis::SweepResult& result, const std::vector<std::string>& coordinates);

// What a sweep found, for a reader (pdw sweep prints it): each branch with its ends, each
// bifurcation, the notes, the brute-force periods slope by slope, the strides simulated.
std::string sweep_report(const analysis::SweepResult& result);

// Creates `dir` if needed and writes sweep.json and sweep.csv atomically.
void write_sweep_files(const std::filesystem::path& dir, const analysis::SweepResult& result,
                        const analysis::SweepSettings& settings, const SweepContext& context);

// sweep.json's "slopes": the spec as written, count, first, last, step.
nlohmann::json slopes_json(const SlopeRange& range);
// sweep.json's "source" for the simplest model, its long-period gait solved for at `start_slope`.
nlohmann::json simplest_sweep_source(double start_slope);
// A walker's source (io/gait_files.hpp) with where its sweep started: start_slope, walk_steps and
// the Jacobian ("exact" or "finite_differences").
nlohmann::json walker_sweep_source(nlohmann::json source, double start_slope, int walk_steps, const std::string& jacobian);

}  // namespace pdw::io
