#pragma once
// `pdw pareto` as a function: the mass-distribution search (search/mass_pareto.hpp: NSGA-II in the
// exact model, cost of transport against max |λ|), the front's two end points certified by the
// two-model certificate (evolve/certify.hpp) at the search's slope, and with a folder: pareto.csv,
// evaluations.csv, pareto.json, the front's walkers as walker files (walkers/front-NN.json) and
// the figure figures/pareto.* (docs/pareto.md).

#include <filesystem>
#include <string>
#include <vector>

#include "commands/request.hpp"
#include "evolve/certify.hpp"
#include "search/mass_pareto.hpp"

namespace pdw::commands {

struct ParetoRequest {
  search::MassParetoSettings settings;
  std::vector<std::string> start_from;  // gene walker files: generation 0 is them and their mutated clones
  std::string cost = "lowest_slope";  // search::parse_cost's words
  bool certify = true;                // certify the front's two end points (15-30 s of CPU each)
  std::filesystem::path out;          // folder for the files; empty: none
  bool plot = true;                   // the figure (with out)
};

struct ParetoResult {
  search::MassParetoResult search;
  search::MassParetoSettings settings;       // as run (the cost parsed)
  std::vector<std::size_t> ends;             // the front's end points (indices into search.evaluations)
  std::vector<evolve::Certificate> certificates;  // of the ends, in that order (with certify)
  std::vector<std::string> summary;          // lines for the terminal
  std::vector<std::filesystem::path> written;
};

// Failure::bad_request for settings out of range (naming the setting, its value and what was
// expected) or a walker file to start from that does not load (naming the file and why);
// Failure::unsuccessful when no genome evaluated has a stable gait (no front).
ParetoResult pareto(const ParetoRequest& request, const Note& note = {});

}  // namespace pdw::commands
