#pragma once
// The models a video can show (`pdw render`, `pdw run`), each as a render::VideoModel: the walker
// file opened as its model (models/registry.hpp), simulated with a frame every 1/fps and drawn
// from its trajectory (models::Model::simulate, scene_clip), its MP4 tagged with what it is.
// Only in a pdw built with video (PDW_HAS_RENDER).
#if defined(PDW_HAS_RENDER)

#include <memory>
#include <string>

#include "commands/request.hpp"
#include "model/walker.hpp"
#include "models/model.hpp"
#include "render/walker/walker_video.hpp"

namespace pdw::commands {

// The gene walker in ODE (pdw::simulate), tagged with io::video_tags: what `pdw run` draws, and
// `pdw render` of a gene walker (its videos byte for byte what they were before the models).
render::VideoModel ode_walker_video(const std::string& walker_path, const Walker& walker);

// Any model drawn from its trajectory's frames, tagged with io::model_video_tags (its name,
// parameters and walker echo).
render::VideoModel model_video(const std::string& walker_path, std::shared_ptr<const models::Model> model);

// The walker file's model, its warnings said as notes.  `model` picks a gene walker's ("ode", the
// default, or "kneed", the exact model); empty = the file's own.  Throws io::WalkerFileError for a
// bad file or a --model the file does not have.
render::VideoModel walker_video_model(const WalkerInput& walker, const std::string& model, const Note& note);

}  // namespace pdw::commands

#endif  // PDW_HAS_RENDER
