#pragma once
// The files `pdw analyse --out DIR` writes, from a GaitAnalysis (analysis/gait_analysis.hpp):
//   gait.json        outcome, steps, step_periods, step_lengths, section_coordinates, sections,
//                    period, transient_steps, periodic, fixed_point, floquet_multipliers ([re, im]),
//                    max_floquet_modulus, stable, cost_of_transport, verdict, analysis_settings, ...
//                    (unknown numbers, and arrays holding one, are null)
//   return_map.csv   n,transient,period_n,period_n1,<coord>_n,<coord>_n1,...  one row per pair of
//                    consecutive steps; transient = 1 for steps before the transient ends
// Read by name by `pdw plot` (render/plot/gait_summary.hpp): keep the keys and columns.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/gait_analysis.hpp"
#include "analysis/settings.hpp"
#include "analysis/simplest_walker.hpp"
#include "io/mechanism_file.hpp"
#include "kneed/stride.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::io {

// gait.json's "source" for the ODE walker: the model, the walker file and walker, the simulation settings.
nlohmann::json walker_gait_source(const std::string& walker_file, const Walker& walker, const SimSettings& sim);

// The same for the simplest walking model started near its period-1 gait ("long" or "short") with
// θ' scaled by 1 + perturbation.
nlohmann::json simplest_gait_source(const analysis::SimplestWalker& model, const std::string& gait,
                                    const Eigen::VectorXd& period_one_gait, double perturbation);
// The same for the exact model: the model, the walker file, its mechanism, slope and gravity, the
// exact model's settings, and the gene walker when the file has genes.
nlohmann::json kneed_gait_source(const std::string& walker_file, const KneedWalkerFile& file,
                                 const kneed::Settings& settings);

// `source` describes what was analysed (model, slope, walker file, ...), echoed under "source".
nlohmann::json gait_json(const analysis::GaitAnalysis& report, const nlohmann::json& source);

std::string return_map_csv(const analysis::GaitAnalysis& report);

// The roughness probe as a text table: one row per step h, one column per coordinate, then the
// plateau of each coordinate.
std::string roughness_table(const analysis::RoughnessProbe& probe, const std::vector<std::string>& coordinates);

// Creates `dir` if needed and writes gait.json and return_map.csv atomically.
void write_gait_files(const std::filesystem::path& dir, const analysis::GaitAnalysis& report,
                       const nlohmann::json& source);

}  // namespace pdw::io
