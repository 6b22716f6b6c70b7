#pragma once
// The files `pdw basin --out DIR` writes from an evolve::Basin:
//   basin.csv    theta,push,outcome,steps,distance   one row per grid cell (distance empty when it fell)
//   basin.json   the walker's orbit (period, states, max |λ|), the grid, the counts per outcome and
//                the θ and push ranges of the converged cells
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "evolve/basin.hpp"

namespace pdw::io {

std::string basin_csv(const evolve::Basin& basin);
nlohmann::json basin_json(const evolve::Basin& basin, const evolve::BasinSettings& settings, const nlohmann::json& source);
// basin.csv and basin.json into `dir` (created), each written atomically.
void write_basin_files(const std::filesystem::path& dir, const evolve::Basin& basin, const evolve::BasinSettings& settings,
                       const nlohmann::json& source);
// One paragraph for the terminal: counts and the converged ranges.
std::string basin_summary(const evolve::Basin& basin);

}  // namespace pdw::io
