#pragma once
// The files of `pdw frontier --out DIR` (docs/frontier.md), written atomically:
//   settings.json           the search's settings; --resume continues only a search of the same ones
//   starts/start-NNNN.json  one finished start (its best genome, value, convergence): the checkpoint
//   starts.csv              one row per start: its frontier slope, period, max |λ|, evaluations, genes
//   convergence.csv         start, generation, evaluations, best score: every start's convergence
//   frontier.csv            slope, walkers reaching it, the best one's start, period, max |λ|, cost of transport
// Numbers are written so that they read back bit for bit (nlohmann's shortest round-trip form);
// NaN is null.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "search/frontier_search.hpp"

namespace pdw::commands {

// One slope of the frontier table: the best of the searched walkers that reach it.
struct FrontierRow {
  double slope = 0.0;
  int walkers_reaching = 0;       // of the walkers looked at
  int start = -1;                 // the best one's start (lowest max |λ|), -1: none reaches it
  search::GaitAtSlope gait;       // its gait there
};

nlohmann::json search_settings_json(const search::SearchSettings& settings);
nlohmann::json start_json(const search::StartResult& start);
// Throws std::runtime_error naming `source` and the key when the JSON is not a start.
search::StartResult start_from_json(const nlohmann::json& json, const std::string& source);

std::filesystem::path start_file(const std::filesystem::path& dir, int start);  // DIR/starts/start-NNNN.json
void write_start_file(const std::filesystem::path& dir, const search::StartResult& start);
// Every DIR/starts/start-*.json, in start order.
std::vector<search::StartResult> read_start_files(const std::filesystem::path& dir);

std::string starts_csv(const std::vector<search::StartResult>& starts, const search::SearchSettings& settings);
std::string convergence_csv(const std::vector<search::StartResult>& starts);
std::string frontier_csv(const std::vector<FrontierRow>& rows);

}  // namespace pdw::commands
