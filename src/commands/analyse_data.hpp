#pragma once
// `pdw analyse --data FILE` and `pdw analyse --trajectory FILE [--event "..."]` as a function: a
// user's table in (sections, or a sampled trajectory and the event that defines the section), the
// analyser on it with no model (analysis/data_analysis.hpp: noise floor from the data, period,
// transient, return maps, multipliers estimated by least squares with bootstrap intervals), for a
// trajectory the largest Lyapunov exponent (analysis/lyapunov.hpp), and gait.json (the schema of
// io/gait_files.hpp, with the multipliers marked as estimates) and return_map.csv.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/data_analysis.hpp"
#include "analysis/lyapunov.hpp"
#include "analysis/verdict.hpp"

namespace pdw::commands {

struct AnalyseDataRequest {
  std::filesystem::path data;          // a table of sections, one per row
  std::filesystem::path trajectory;    // or a sampled trajectory, one sample per row
  std::string event;                   // with a trajectory: the section's event; empty: the exponent alone
  std::vector<std::string> columns;    // the state (default: all but time and the event column)
  std::optional<double> tolerance;     // periodicity and transient tolerance; unset: from the data
  int bootstrap_samples = 500;
  std::uint64_t seed = 1;              // of the bootstrap
  std::string embed;                   // a trajectory column to delay-embed (default: the state as it is)
  analysis::LyapunovSettings lyapunov; // dimension, delay, Theiler window (0: from the data)
  std::filesystem::path out;           // folder for gait.json and return_map.csv; empty: none
};

struct AnalyseDataResult {
  std::optional<analysis::DataAnalysis> sections;     // with --data, or a trajectory with an event
  std::optional<analysis::LyapunovEstimate> lyapunov; // with a trajectory
  nlohmann::json gait;                                 // gait.json's document
  analysis::PeriodicityVerdict verdict;                // of the sections (empty without)
  std::vector<std::filesystem::path> written;
};

// Failure::bad_request for a request naming neither or both files, an event without a
// trajectory, or fewer sections than the estimate needs (saying how many it needs);
// Failure::unsuccessful when a periodic gait's transient leaves too few for either fit; io::InputError / std::invalid_argument (passed through) for a bad table.
AnalyseDataResult analyse_data(const AnalyseDataRequest& request);

// gait.json for the sections (gait_json's schema; the multipliers are the estimates, with how
// they were made) and, when given, the exponent under largest_lyapunov_exponent.
nlohmann::json data_gait_json(const analysis::DataAnalysis& analysis, const nlohmann::json& source,
                              const analysis::LyapunovEstimate* lyapunov);
nlohmann::json lyapunov_json(const analysis::LyapunovEstimate& estimate);

}  // namespace pdw::commands
