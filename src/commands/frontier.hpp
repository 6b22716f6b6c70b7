#pragma once
// `pdw frontier` as a function (docs/frontier.md): the multi-start optimiser search (src/search)
// for the steepest slope at which a gene walker's gait is stable and reached from its own start,
// in the exact model; each finished start checkpointed in DIR/starts/ (resumable), then the
// frontier table over the best starts' walkers, their walker files, the CSVs and the figures.

#include <filesystem>
#include <string>
#include <vector>

#include "commands/frontier_files.hpp"
#include "commands/request.hpp"
#include "search/frontier_search.hpp"

namespace pdw::commands {

struct FrontierRequest {
  search::SearchSettings settings;       // starts, seed, CMA-ES, push mode, objective, threads
  std::vector<WalkerInput> start_from;   // seed walkers (gene walker files); empty: uniform starts
  std::filesystem::path out;             // required
  bool resume = false;                   // continue the search already in `out`
  int best = 10;                         // the best starts whose walkers make the table and are written
  double table_step = 0.01;              // [rad] the table's slopes: slope_min, + step, ... up to the best frontier
  bool plot = true;                      // the figures (gnuplot)
  std::string command_line;              // echoed in the walker files' provenance
};

struct FrontierResult {
  std::vector<search::StartResult> starts;  // in start order
  int resumed = 0;                          // starts read back from DIR/starts
  std::vector<FrontierRow> table;
  int best_start = -1;                      // the start with the highest score
  std::vector<std::filesystem::path> written;
  std::vector<std::string> skipped_figures; // a figure that could not be drawn, and why
  std::string summary;                      // "100 starts: 37 reach a slope ...; steepest 0.1234 (start 7, period 2, max |λ| 0.81)"
};

// Failure::bad_request for bad settings, a seed file that is not a gene walker, an `out` that
// already holds another search (or one with other settings under --resume).  Notes: one progress
// line per finished start.
FrontierResult frontier(const FrontierRequest& request, const Note& note = {});

}  // namespace pdw::commands
