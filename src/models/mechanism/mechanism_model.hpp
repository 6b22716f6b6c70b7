#pragma once
// The exact planar model (src/kneed) as a pdw model: a walker file that describes a mechanism
// (the compass gait, kneed walkers, round feet: io/mechanism_file.hpp), or a gene walker mapped
// onto the mechanism exactly as the ODE walker builds its bodies.  Its stride maps have exact
// Jacobians (kneed/stride_map.hpp); its walk, analysis and sweep are evolve/kneed_walk.hpp's and
// evolve/sweep_models.hpp's.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "models/model.hpp"
#include "models/registry.hpp"

namespace pdw::models::mechanism {

std::unique_ptr<Model> open(const nlohmann::json& doc, const std::string& source, const OpenOptions& options);

}  // namespace pdw::models::mechanism
