#pragma once
// The files `pdw pareto --out DIR` writes from a mass-distribution search (search/mass_pareto.hpp):
//   pareto.csv        the front, one row per walker on it, by objective 1 up: its objectives, period,
//                     max |λ|, costs of transport, speed, lowest stable slope, where its mass sits and
//                     its genes
//   evaluations.csv   the same columns for every genome evaluated, with feasible and the failure
//   pareto.json       the settings, the counts, the front (with each walker's file) and the end
//                     points' certificates
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "search/mass_pareto.hpp"

namespace pdw::commands {

std::string mass_points_csv(const std::vector<search::MassPoint>& points, const std::vector<std::size_t>& rows,
                            const search::MassParetoSettings& settings);
nlohmann::json mass_pareto_settings_json(const search::MassParetoSettings& settings);
nlohmann::json mass_point_json(const search::MassPoint& point, const search::MassParetoSettings& settings);

// pareto.csv, evaluations.csv and pareto.json (`json`, made by the caller) into `dir` (created),
// each written atomically.
void write_pareto_files(const std::filesystem::path& dir, const search::MassParetoResult& result,
                        const search::MassParetoSettings& settings, const nlohmann::json& json);

}  // namespace pdw::commands
