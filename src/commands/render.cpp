#if defined(PDW_HAS_RENDER)
#include "commands/render.hpp"

#include "commands/failure.hpp"
#include "commands/video_models.hpp"
#include "io/walker_file.hpp"
#include "core/pixel_size.hpp"

namespace pdw::commands {

void make_video(const render::VideoJob& job, const VideoOutput& output) {
  std::ostream null(nullptr);
  const std::function<render::FrameProgress(const std::string&)> frames =
      output.frames ? output.frames : [](const std::string&) { return render::FrameProgress{}; };
  try {
    render::make_video(job, frames, output.wrote ? *output.wrote : null, output.simulated ? *output.simulated : null);
  } catch (const render::NoCompleteStep& e) {
    unsuccessful(message_of(e));
  } catch (const render::StepsBeyondVideo& e) {
    unsuccessful(message_of(e));
  }
}

void render_walker(const RenderRequest& r, const VideoOutput& output, const Note& note) {
  render::VideoJob job = r.job;
  const auto size = parse_pixel_size(r.size);
  if (!size) bad_request(field("size") + " " + r.size + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  job.render.width = size->width;
  job.render.height = size->height;
  if (r.camera == "fixed") job.render.camera.mode = render::CameraMode::fixed;
  else if (r.camera != "follow") bad_request(field("camera") + " " + r.camera + ": expected follow or fixed");
  job.render.shadow = r.shadow;
  job.render.overlay = r.overlay;
  try {
    render::check_video_job(job);
    job.model = walker_video_model(r.walker, r.model, note);
  } catch (const render::VideoJobError& e) {
    bad_request(message_of(e));
  } catch (const io::WalkerFileError& e) {
    bad_request(message_of(e));
  }
  make_video(job, output);
}

}  // namespace pdw::commands
#endif  // PDW_HAS_RENDER
