#pragma once
// Walker files (JSON): the 11 genes, slope, gravity and model options, plus free-form
// `provenance` and `report` objects that pdw writes and ignores on reading.  Reading is strict:
// a missing gene, a wrong type, an unknown key or an out-of-range gene is an error naming the
// file, the key, the value and what was expected.
//
//   { "format": "pdw-walker/1",
//     "genes": { "sphere_radius": 0.2363, ..., "theta": 0.3 },
//     "slope": 0.2974, "gravity": 0.5099,
//     "options": { "initial_push": 0.0, "stance_knee_latch": false },
//     "theta_max": 0.6 }      (optional: θ's range widened past the paper's 0.3, its footnote 6)

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/field_error.hpp"
#include "model/walker.hpp"

namespace pdw::io {

// What is wrong with a walker file; a message that names a field of the request that opened it
// (allow_out_of_range, model) keeps it (core/field_error.hpp).
struct WalkerFileError : std::runtime_error, NamesFields {
  explicit WalkerFileError(const Message& what) : std::runtime_error(what.text()), NamesFields(what) {}
};
// The file is a walker of another model (models/registry.hpp): its 'model' names one, or it
// describes a mechanism.  What reads only gene walkers (evolve's start, crosscheck) says so.
struct NotAGeneWalker : WalkerFileError {
  NotAGeneWalker(const std::string& what, std::string model) : WalkerFileError(what), model(std::move(model)) {}
  std::string model;  // "mechanism", "rimless_wheel", "simplest", or the unknown name the file gives
};
// "... is a rimless_wheel walker ...: only a gene walker (model ode_walker) can be evolved ...": what
// evolve's start walkers (walker.start_from, --start-from) say of one.
std::string not_evolvable(const NotAGeneWalker& e);

struct WalkerFile {
  Walker walker;
  double theta_max = theta_gene.hi;
  nlohmann::json provenance;   // null when absent
  nlohmann::json report;       // null when absent
  std::vector<std::string> warnings;  // out-of-range genes when they are allowed
};

// `source` names the input in messages (a path, or "<string>").
WalkerFile parse_walker(const std::string& text, const std::string& source, bool allow_out_of_range = false);
WalkerFile load_walker_file(const std::filesystem::path& path, bool allow_out_of_range = false);

nlohmann::json walker_to_json(const Walker& walker);
// Writes atomically; provenance/report are written when not null.
void save_walker_file(const std::filesystem::path& path, const Walker& walker, double theta_max,
                      const nlohmann::json& provenance = nullptr, const nlohmann::json& report = nullptr);

}  // namespace pdw::io
