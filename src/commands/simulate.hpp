#pragma once
// `pdw simulate` as a function: one walk of a walker file from its initial condition to its
// outcome, by the file's own model (models/registry.hpp; a gene walker by the ODE walker, or the
// exact model with --model kneed), its summary, and summary.json, trajectory.csv and events.csv
// when a folder is given.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands/request.hpp"
#include "models/model.hpp"
#include "sim/simulate.hpp"

namespace pdw::commands {

struct SimulateRequest {
  WalkerInput walker;
  std::string model;               // empty: the file's own; "ode" or "kneed" for a gene walker
  std::optional<double> seconds;   // simulated time limit (0 = none); unset: 60, or none when sim.max_steps is set
  // Time between trajectory rows (with out).  Unset: 0.01, as a whole number of the ODE walker's
  // time steps (sim.dt), on which its rows are taken; a value set must be one (sim/simulate.hpp).
  std::optional<double> sample_interval;
  bool section_rows = false;       // and a row at each section (models::SimulationLimits::section_rows)
  SimSettings sim;                 // its max_steps: the heel strikes to walk (0 = no limit); the rest the ODE walker's
  std::filesystem::path out;       // folder for the three files; empty: none, no trajectory kept
  bool keep_trajectory = false;    // sample the trajectory's rows even without out (Python)
};

// The rows' interval `r` asks for: its own, else 0.01 rounded to a whole number (≥ 1) of sim.dt.
double sample_interval(const SimulateRequest& r);

struct SimulateResult {
  std::string model;               // the model simulated (models::Model::name)
  models::Trajectory walk;
  nlohmann::json summary;          // summary.json's document
  std::vector<std::string> warnings;  // the walker file's
  std::vector<std::filesystem::path> written;  // summary.json, trajectory.csv, events.csv (with out)
};

// Failure::bad_request when neither steps nor seconds would end the walk; io::WalkerFileError for
// a walker file that does not read (or a --model its model does not take).
SimulateResult simulate(const SimulateRequest& request);
// The same for a model already open (Python's walkers): the request's walker and model are not
// read, the summary's walker_file is `walker_file`.
SimulateResult simulate(const models::Model& model, const SimulateRequest& request, const std::string& walker_file);

}  // namespace pdw::commands
