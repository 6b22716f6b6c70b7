#pragma once
// The rimless wheel (rimless_wheel.hpp) as a pdw model, opened from its walker file:
//
//   { "format": "pdw-walker/1", "model": "rimless_wheel",
//     "spokes": 8, "spoke_length": 1.0, "hub_mass": 1.0,      (n; l [m]; m [kg])
//     "gravity": 9.81, "slope": 0.08,                          ([m/s^2]; γ [rad])
//     "start": { "omega": 1.5 },                               (ω just after an impact [rad/s])
//     "provenance": { ... } }                                  (optional, free-form)
//
// Strict like every walker file: unknown, missing, mistyped or out-of-range keys are errors
// (io::WalkerFileError) naming the file, the key, the value and what was expected.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "models/model.hpp"
#include "models/rimless/rimless_wheel.hpp"

namespace pdw::models::rimless {

// `doc` is the file's JSON, `source` its name for messages.
std::unique_ptr<Model> open(const nlohmann::json& doc, const std::string& source);

// The wheel and its start as the file gives them (what open() builds its model from).
struct WheelFile {
  RimlessWheel wheel;
  double start_omega = 0.0;
};
WheelFile parse(const nlohmann::json& doc, const std::string& source);

}  // namespace pdw::models::rimless
