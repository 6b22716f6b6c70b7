#pragma once
// Walker files as the exact model (src/kneed) takes them: a gene walker file (walker_file.hpp),
// mapped onto the mechanism exactly as the ODE walker builds its bodies, or a file that describes
// the mechanism itself with general parameters (classic models: the compass gait, the simplest
// walker), which only the exact model can simulate.  Strict like the gene files: unknown keys,
// missing keys, wrong types and out-of-range values are errors naming the file, the key, the
// value and what was expected.
//
//   { "format": "pdw-walker/1",
//     "mechanism": {
//       "thigh": { "length": 0.5, "mass": 5, "com_along": 0.5, "com_across": 0, "inertia": 0 },
//       "shank": { "length": 0.5, "mass": 0, "com_along": 0, "com_across": 0, "inertia": 0 },
//       "foot": { "radius": 0, "forward": 0 },
//       "hip_mass": 10,
//       "knees": "locked" },                 ("free", "locked", "stance_latch" or "bilateral_latch")
//     "slope": 0.0525, "gravity": 9.81,
//     "start": { "stance_thigh": 0.27, "swing_thigh": -0.27, "swing_knee": 0,
//                "stance_thigh_rate": -1.09, "swing_thigh_rate": -0.38, "swing_knee_rate": 0 },
//     "ignore_mid_stance_scuff": true,       (optional, default false)
//     "provenance": { ... } }                (optional, free-form)
//
// Segment frames and signs are kneed/mechanism.hpp's; "start" is a section state just after a heel
// strike (the stance knee on its stop), in the section coordinates of kneed/stride_map.hpp.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "evolve/kneed_walk.hpp"
#include "io/walker_file.hpp"
#include "kneed/mechanism.hpp"
#include "kneed/walk.hpp"
#include "model/walker.hpp"

namespace pdw::io {

struct KneedWalkerFile {
  kneed::Mechanism mechanism;
  kneed::WalkStart start;
  bool ignore_mid_stance_scuff = false;
  std::optional<Walker> genes;        // the gene walker, when the file has genes
  nlohmann::json provenance;          // null when absent
  std::vector<std::string> warnings;  // out-of-range genes when they are allowed
};

KneedWalkerFile parse_kneed_walker(const std::string& text, const std::string& source, bool allow_out_of_range = false);
KneedWalkerFile load_kneed_walker_file(const std::filesystem::path& path, bool allow_out_of_range = false);

// The exact model's walker the file describes, with its settings (ignore_mid_stance_scuff).
evolve::KneedWalker kneed_walker(const KneedWalkerFile& file);

// The "mechanism" object of a walker file.
nlohmann::json mechanism_to_json(const kneed::Mechanism& m);

}  // namespace pdw::io
