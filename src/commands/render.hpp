#pragma once
// `pdw render` as a function: a walker file of any model simulated by that model
// (commands/video_models.hpp) and drawn (render::make_video): an MP4, PNG frames and/or a
// filmstrip of one step.  Everything that can fail is checked before the
// simulation starts.  Only in a pdw built with video (PDW_HAS_RENDER).
#if defined(PDW_HAS_RENDER)

#include <string>

#include "commands/request.hpp"
#include "commands/video.hpp"
#include "render/walker/walker_video.hpp"

namespace pdw::commands {

struct RenderRequest {
  WalkerInput walker;
  std::string model;              // --model: "ode" (default) or "kneed" for a gene walker; empty = the file's own
  std::string size = "1280x720";  // WIDTHxHEIGHT
  std::string camera = "follow";  // follow (moves with the hip) or fixed
  bool shadow = true, overlay = true;
  render::VideoJob job;           // its outputs, length and encoder settings (size and camera from above)
};

// Failure::bad_request for a size, camera, setting or output that cannot be used, or a bad walker
// file; Failure::unsuccessful for a filmstrip of a walker that falls before its first step.  Notes
// the walker file's warnings.
void render_walker(const RenderRequest& request, const VideoOutput& output = {}, const Note& note = {});

// A checked job drawn: NoCompleteStep as Failure::unsuccessful.  What `pdw run` draws with.
void make_video(const render::VideoJob& job, const VideoOutput& output);

}  // namespace pdw::commands

#endif  // PDW_HAS_RENDER
