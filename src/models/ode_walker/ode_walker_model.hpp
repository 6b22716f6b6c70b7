#pragma once
// The ODE walker (src/sim, the paper's 11-gene walker in the Open Dynamics Engine) as a pdw model:
// a gene walker file (io/walker_file.hpp) read as it always was, simulated by pdw::simulate, its
// stride maps those of evolve/walker_stride_map.hpp (finite-difference Jacobians), its analysis
// and sweep as evolve/gait_walks.hpp and evolve/sweep_models.hpp do them.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "models/model.hpp"
#include "models/registry.hpp"

namespace pdw::models::ode_walker {

std::unique_ptr<Model> open(const nlohmann::json& doc, const std::string& source, const OpenOptions& options);

}  // namespace pdw::models::ode_walker
