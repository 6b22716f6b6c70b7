#pragma once
// The experiment config as JSON, laid out as the TOML file is ([walker] -> "walker": {...},
// [[stage]] -> "stage": [...]), driven by the field table (evolve/experiment_fields.hpp).  The echo
// goes into config.json and into every walker file a run writes (provenance.config), and reads
// back as a config (`--config config.json`) that reproduces the run bit for bit: start walkers are
// echoed by their absolute paths.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "evolve/experiment_config.hpp"

namespace pdw::io {

nlohmann::json to_json(const evolve::ExperimentConfig& config);

// Keys left out keep the paper's defaults; unknown keys and bad values throw InputError
// (io/input_file.hpp) or, for a value out of its range, evolve::SettingError: "config 'SOURCE': key
// 'K' = V: expected ...".  Relative walker.start_from paths are taken
// relative to `base_dir` (the config file's folder) and their walker files are read.
evolve::ExperimentConfig experiment_config_from_json(const nlohmann::json& json, const std::string& source,
                                                     const std::filesystem::path& base_dir);

}  // namespace pdw::io
