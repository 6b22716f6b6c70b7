#pragma once
// `pdw analyse` as a function: a walk in, its gait out (period, transient, fixed point, Floquet
// multipliers, verdict), and gait.json and return_map.csv when a folder is given.  The walk is the
// simplest walking model near its period-1 gait (no walker file), or a walker file's own model
// (models/registry.hpp: a rimless wheel, a mechanism in the exact model, a gene walker in the ODE
// walker or, with --model kneed, the exact model), with its exact Jacobian where it has one.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/gait_analysis.hpp"
#include "analysis/verdict.hpp"
#include "commands/request.hpp"
#include "evolve/walker_analysis.hpp"
#include "models/model.hpp"
#include "sim/simulate.hpp"

namespace pdw::commands {

struct AnalyseRequest {
  WalkerInput walker;            // no file: the simplest walking model
  std::string model;             // "simplest" (no file); with a file: empty (its own model), or "ode" / "kneed" for a gene walker
  std::string gait = "long";     // the simplest model's period-1 gait to start near: long or short
  double slope = 0.009;          // the simplest model's slope, 0 < slope < 0.1
  double perturbation = 1e-3;    // relative perturbation of the simplest model's start
  int steps = 80;                // steps to walk
  evolve::AnalysisOverrides overrides;  // tolerances the model's defaults give otherwise
  SimSettings sim;               // the ODE walker's
  bool roughness = false;        // probe the stride map's smoothness
  bool full_state = false;       // ODE walker: the 8 coordinates instead of the section
  std::filesystem::path out;     // folder for gait.json and return_map.csv; empty: none
};

struct AnalyseResult {
  std::string model;                   // the model analysed (models::Model::name)
  analysis::GaitAnalysis report;
  nlohmann::json gait;                 // gait.json's document
  std::string roughness_table;         // with roughness: the table of the probe, else empty
  analysis::PeriodicityVerdict verdict;
  std::vector<std::filesystem::path> written;  // gait.json, return_map.csv (with out)
};

// Notes: the walker file's warnings ("warning: ..."), and that the ODE walker's walk is analysed
// on the full state when its heel strikes release the stance knee.  Failure::bad_request for a
// request that does not name one walk (a file with --model simplest, neither) or a slope outside
// (0, 0.1).
AnalyseResult analyse(const AnalyseRequest& request, const Note& note = {});
// The same for a model already open (Python's walkers): the request's walker, model, gait, slope
// and perturbation are not read.
AnalyseResult analyse(const models::Model& model, const AnalyseRequest& request, const Note& note = {});

}  // namespace pdw::commands
