#pragma once
// `pdw sweep` as a function: the bifurcation diagram of a model in the slope
// (analysis::sweep_slopes), and sweep.json and sweep.csv when a folder is given.  This is where
// the model is chosen (the simplest walking model, or a walker file's own model: models/registry.hpp),
// its start and its slopes checked, and the flags' overrides put over the model's defaults.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/sweep.hpp"
#include "commands/request.hpp"
#include "evolve/sweep_models.hpp"
#include "sim/simulate.hpp"

namespace pdw::commands {

struct SweepRequest {
  WalkerInput walker;                  // no file: --model simplest
  std::string model;                   // "simplest" (no file); with a file: empty (its own), or "ode" / "kneed" for a gene walker
  std::string slopes;                  // A:B:STEP, A:B:nN, G or G1,G2,... (io/slope_range.hpp)
  std::optional<double> start_slope;   // where the period-1 orbit is solved for; unset: the model's own
  evolve::SweepOverrides overrides;    // the model's numerical defaults replaced
  analysis::SweepSettings settings;    // its max_period, follow_branches, brute_force
  SimSettings sim;                     // the ODE walker's
  int walk_steps = 100;                // a walker's free walk that starts Newton
  std::filesystem::path out;           // folder for sweep.json and sweep.csv; empty: none
};

struct SweepOutcome {
  analysis::SweepResult result;
  analysis::SweepSettings settings;    // as swept: the model's defaults and the overrides
  std::vector<std::string> warnings;   // the model's and its file's
  std::string report;                  // the text summary (io::sweep_report)
  nlohmann::json sweep;                // sweep.json's document
  std::vector<std::filesystem::path> written;  // sweep.json, sweep.csv (with out)
};

// Notes the slopes and the start before the sweep.  Failure::bad_request for slopes that do not
// parse or lie outside the model's range, a start outside the slopes, too few kept steps to tell a
// period, --fd-step for a model with an exact Jacobian, and a model without its walker file (or with one it
// takes none); Failure::unsuccessful when there is no period-1 orbit at the start.
SweepOutcome sweep(const SweepRequest& request, const Note& note = {});

}  // namespace pdw::commands
