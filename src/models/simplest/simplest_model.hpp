#pragma once
// The simplest walking model (analysis/simplest_walker.hpp, Garcia et al. 1998) as a pdw model,
// started near its period-1 gait (long or short) with θ' scaled by 1 + perturbation.  From the
// command line (`--model simplest --slope G`) or from a walker file:
//
//   { "format": "pdw-walker/1", "model": "simplest", "slope": 0.009,
//     "gait": "long", "perturbation": 0.001 }          (gait and perturbation optional)
//
// Time is in units of sqrt(l/g), lengths in leg lengths, energy in M l g.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "models/model.hpp"

namespace pdw::models::simplest {

// Throws std::invalid_argument for a slope outside (0, 0.1) or a gait not "long" or "short".
std::unique_ptr<Model> simplest_model(double slope, const std::string& gait = "long", double perturbation = 1e-3,
                                      std::string source = "");
std::unique_ptr<Model> open(const nlohmann::json& doc, const std::string& source);

}  // namespace pdw::models::simplest
