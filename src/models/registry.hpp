#pragma once
// The one list of models (registry.cpp), and the walker file's choice among them: its `model`
// field ("rimless_wheel", "mechanism", "ode_walker", "simplest"), or what its content implies (a
// "mechanism" object: the exact model; "genes": a gene walker, which has two models, the ODE
// walker and the exact model, and is the one case `--model` chooses).  Files written before the
// field existed read as they always did.

#include <memory>
#include <string>
#include <vector>

#include "models/model.hpp"
#include "sim/simulate.hpp"

namespace pdw::models {

struct OpenOptions {
  // --model: empty = the file's own.  "ode" (the ODE walker) or "kneed" (the exact model) picks one
  // of a gene walker's two models; for any other file it may only name the file's own.
  std::string model{};
  std::string gene_walker = "ode";   // what a gene walker opens as when `model` is empty: "ode" or "kneed"
  bool allow_out_of_range = false;   // genes outside the paper's ranges accepted, with a warning
  SimSettings sim{};                 // the ODE walker's integration settings
  bool full_state = false;           // the ODE walker's `pdw analyse` walk on the full planar state
};

struct ModelInfo {
  std::string name;                  // the `model` field's value
  std::string what;                  // one line, for --help and docs
};
const std::vector<ModelInfo>& registered_models();
// The models, as rimless_wheel (…), mechanism (…), …: what a command tells it takes (pdw: in --help).
std::string models_help();

// Throws io::WalkerFileError naming the file, the key, the value and what was expected.
std::unique_ptr<Model> open_walker_file(const std::string& path, const OpenOptions& options = {});
std::unique_ptr<Model> parse_walker_model(const std::string& text, const std::string& source, const OpenOptions& options = {});

}  // namespace pdw::models
