#pragma once
// The models a video can show (`pdw render`, `pdw run`), each as a render::VideoModel: how it is
// simulated with a scene snapshot every frame and what its MP4's metadata says.  A walker file says
// its model: genes → the ODE walker (src/sim), a "mechanism" → the exact model (src/kneed, drawn
// by kneed/scene_clip.hpp).  Only in a pdw built with video (PDW_HAS_RENDER).
#if defined(PDW_HAS_RENDER)

#include <string>

#include "commands/request.hpp"
#include "evolve/kneed_walk.hpp"
#include "model/walker.hpp"
#include "render/walker/walker_video.hpp"

namespace pdw::commands {

// The gene walker in ODE (pdw::simulate), tagged with io::video_tags.
render::VideoModel ode_walker_video(const std::string& walker_path, const Walker& walker);

// A mechanism in the exact model (evolve::simulate_kneed), tagged with io::mechanism_video_tags.
render::VideoModel mechanism_video(const std::string& walker_path, const evolve::KneedWalker& walker);

// The walker file's model, its warnings said as notes.  Throws io::WalkerFileError for a bad file.
render::VideoModel walker_video_model(const WalkerInput& walker, const Note& note);

// What `pdw render` draws, for its --help.
inline constexpr const char* video_models_help =
    "a gene walker (genes: the ODE walker) or a mechanism (the exact model: compass gait, kneed, round feet)";

}  // namespace pdw::commands

#endif  // PDW_HAS_RENDER
