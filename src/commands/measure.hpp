#pragma once
// `pdw measure` as a function: the measures users compare walkers by, for any model through the
// model interface (models/model.hpp: its walk, stride map and family in the slope):
//   - the gait sensitivity norm (Hobbelen & Wisse 2007) to a step-down of height h, at h and at
//     a second, smaller height, with whether the two agree (the norm is a linearised measure);
//   - the mean first-passage time on a slope drawn N(slope, sigma^2) each step (Byl & Tedrake
//     2009), as a Markov chain on a mesh of the reachable section states and by Monte Carlo;
//   - the basin size: the share of a box of section states around the orbit that converges.
// The work is analysis/ (gait_sensitivity, first_passage_chain, first_passage_monte_carlo,
// section_basin); this finds the orbit, picks the settings and writes measures.json.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/first_passage_chain.hpp"
#include "analysis/first_passage_monte_carlo.hpp"
#include "analysis/gait_sensitivity.hpp"
#include "analysis/section_basin.hpp"
#include "commands/request.hpp"

namespace pdw::commands {

struct MeasureRequest {
  WalkerInput walker;
  std::string model;                   // a gene walker's: empty or "kneed" (the exact model), "ode"
  int walk_steps = 300;                // walked from the start to find the orbit
  double height = 1e-4;                // step-down [the model's length unit]
  double second_height = 0.0;         // the linearity check's; 0: a quarter of `height`
  double agreement = 0.02;             // the two norms agree within this relative difference
  analysis::GaitSensitivitySettings gsn;
  double sigma = 0.01;                 // of the random slope [rad]
  analysis::MonteCarloSettings monte_carlo;
  int mesh_resolution = 20;            // cells across the Monte Carlo walks' range, per coordinate
  analysis::MarkovChainSettings chain; // its bins, cells and memory (widths from mesh_resolution)
  analysis::SectionBasinSettings basin;
  std::filesystem::path out;           // folder for measures.json; empty: none
};

struct MeasureResult {
  std::string model;                   // the model measured (models::Model::name())
  double slope = 0.0;
  int period = 0;
  double max_multiplier = 0.0;
  std::vector<Eigen::VectorXd> orbit;
  std::string disturbance;             // how the step-down was applied, in words
  double slope_change = 0.0;           // delta of the slope step at `height`
  analysis::GaitSensitivity gsn, gsn_second;
  std::optional<analysis::GaitSensitivity> gsn_slope_step;  // at `height`, when gsn is the model's exact step-down
  bool linear = false;                 // the two heights' norms agree within `agreement`
  analysis::FirstPassageMonteCarlo monte_carlo;
  analysis::FirstPassageChain chain;
  std::string chain_failure;           // the mesh was refused (MeshTooLarge): why
  std::string agreement;               // how the chain and Monte Carlo compare, in words
  analysis::SectionBasin basin;
  std::vector<std::string> summary;    // the lines pdw prints
  std::filesystem::path written;       // measures.json (with out)
};

// Failure::bad_request for bad settings or a mesh too large; Failure::unsuccessful when the
// walker has no orbit (it falls, or Newton fails from its walk).
MeasureResult measure(const MeasureRequest& request, const Note& note = {});

}  // namespace pdw::commands
