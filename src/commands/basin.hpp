#pragma once
// `pdw basin` as a function: from which initial leg angle and push a walker's walk converges onto
// its own orbit (evolve::measure_basin), and basin.csv and basin.json when a folder is given.  The
// grid varies a gene walker's start, so it takes gene walkers only (in the exact model, or the ODE
// walker with --model ode); any other model is a bad request saying so.

#include <filesystem>
#include <string>
#include <vector>

#include "commands/request.hpp"
#include "evolve/basin.hpp"

namespace pdw::commands {

struct BasinRequest {
  WalkerInput walker;
  std::string theta, push;         // the grid, A:B:STEP each (as pdw sweep's slopes), at most 10000 values
  std::string model;               // empty or "kneed": the exact model; "ode": the ODE walker
  evolve::BasinSettings settings;  // its steps, tolerance, sim and threads (model and grid from above)
  std::filesystem::path out;       // folder for basin.csv and basin.json; empty: none
};

struct BasinResult {
  std::string model;               // "kneed" or "ode", as measured
  evolve::Basin basin;
  evolve::BasinSettings settings;  // as measured, with the model and the grid
  std::string summary;             // "orbit: period 1, max |λ| 0.422; 4 starts: 1 converged, 0 another gait, 3 fell; ..."
  std::vector<std::filesystem::path> written;  // basin.csv, basin.json (with out)
};

// Failure::bad_request for a grid that does not parse or a walker file without genes;
// Failure::unsuccessful when the walker's
// own walk has no orbit to converge to.
// Notes: the walker file's warnings.
BasinResult basin(const BasinRequest& request, const Note& note = {});

}  // namespace pdw::commands
