#pragma once
// The experiment config read from a file: TOML (assets/configs/paper.toml documents every key), or
// the JSON echo a run writes (config.json), chosen by the file's extension.  Both go through the
// same field table (evolve/experiment_fields.hpp): keys left out keep the paper's defaults, and
// unknown keys and bad values are errors naming the file, the key, the value and what was expected.
// walker.start_from paths are relative to the config file; their walker files are read here.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evolve/experiment_config.hpp"

namespace pdw::io {

// Throws InputError (io/input_file.hpp) or evolve::SettingError "config 'FILE': ..." naming the key.
evolve::ExperimentConfig load_experiment_config(const std::filesystem::path& path);
// The config, and which of `keys` ("section.name", not [[stage]] keys) the file leaves out: a run's
// echo that predates a key (evolve/resume_check.hpp's keys_added_later).
struct ConfigAndGaps {
  evolve::ExperimentConfig config;
  std::vector<std::string> missing;
};
ConfigAndGaps load_experiment_config(const std::filesystem::path& path, const std::vector<std::string>& keys);
// `source` names the text in messages and is the path start_from is relative to.
evolve::ExperimentConfig parse_experiment_config(const std::string& toml_text, const std::string& source);

// TOML as JSON, keeping integers and floats apart: tables become objects, [[arrays]] arrays.
// Throws InputError "config 'SOURCE': not valid TOML at line N: ...".
nlohmann::json toml_as_json(const std::string& toml_text, const std::string& source);

}  // namespace pdw::io
