// `pdw render WALKER.json --out gait.mp4 [--seconds T | --steps N] [--fps 30] [--size 1280x720]
//  [--preset veryfast] [--crf 23] [--frames DIR] [--filmstrip FILE.png]`: the walker's video, PNG
// frames and/or filmstrip (app/walker_video.hpp).  Everything that can fail is checked before the
// simulation starts.
#if defined(PDW_HAS_RENDER)
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "app/walker_video.hpp"
#include "core/pixel_size.hpp"
#include "io/walker_file.hpp"

namespace {

using pdw::app::CommandFailed;

struct Args {
  pdw::app::WalkerInput walker;
  std::string size = "1280x720";
  std::string camera = "follow";
  bool no_shadow = false, no_overlay = false;
  pdw::app::VideoJob job;
};

void run(Args a) {
  auto& s = a.job.render;
  const auto size = pdw::parse_pixel_size(a.size);
  if (!size) throw CommandFailed("--size " + a.size + ": expected WIDTHxHEIGHT, e.g. 1280x720", 2);
  s.width = size->width;
  s.height = size->height;
  if (a.camera == "fixed") s.camera.mode = pdw::render::CameraMode::fixed;
  else if (a.camera != "follow") throw CommandFailed("--camera " + a.camera + ": expected follow or fixed", 2);
  s.shadow = !a.no_shadow;
  s.overlay = !a.no_overlay;
  pdw::app::check_video_job(a.job);
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(a.walker.file, a.walker.allow_out_of_range);
  pdw::app::print_warnings("", file.warnings);
  a.job.walker_name = a.walker.file;
  a.job.walker = file.walker;
  pdw::app::make_video(a.job);
}

void add(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Simulate a walker and draw it: MP4 video, PNG frames, filmstrip of a step");
  auto a = std::make_shared<Args>();
  auto& job = a->job;
  pdw::app::add_walker_input(*cmd, a->walker, "WALKER", "Walker file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", job.mp4, "MP4 file to write (H.264, yuv420p, +faststart)");
  auto* secs = pdw::app::add_setting_flag(*cmd, "--seconds", job.seconds, pdw::app::seconds_setting("Simulated time to show"));
  auto* steps = pdw::app::add_setting_flag(*cmd, "--steps", job.steps, pdw::app::steps_setting("Simulate until this many heel strikes instead"));
  secs->excludes(steps);
  cmd->add_option("--fps", job.render.fps, "Frames per simulated time unit")->capture_default_str();
  cmd->add_option("--size", a->size, "Frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd->add_option("--preset", job.render.preset, "libx264 preset")->capture_default_str();
  cmd->add_option("--crf", job.render.crf, "libx264 constant rate factor (0..51, lower = better)")->capture_default_str();
  cmd->add_option("--frames", job.frames_dir, "Also write every frame as a PNG into this folder");
  cmd->add_option("--filmstrip", job.filmstrip, "Write one step as a row of frames (PNG), heel and knee strikes marked");
  cmd->add_option("--tiles", job.tiles, "Frames in the filmstrip")->capture_default_str();
  cmd->add_option("--camera", a->camera, "follow (the camera moves with the hip) or fixed")->capture_default_str();
  cmd->add_option("--distance", job.render.camera.distance, "Camera distance (0 = automatic)")->capture_default_str();
  cmd->add_option("--elevation", job.render.camera.elevation_deg, "Camera elevation, degrees")->capture_default_str();
  cmd->add_option("--azimuth", job.render.camera.azimuth_deg, "Camera azimuth from the hinge axis, degrees")
      ->capture_default_str();
  cmd->add_option("--msaa", job.render.msaa_samples, "Anti-aliasing samples: 0, 2 or 4 (slower)")->capture_default_str();
  cmd->add_flag("--no-shadow", a->no_shadow, "Do not draw the drop shadow");
  cmd->add_flag("--no-overlay", a->no_overlay, "Do not print time and step count on the frames");
  cmd->callback([a] {
    try {
      run(*a);
    } catch (const pdw::io::WalkerFileError& e) {
      throw CommandFailed(e.what(), 2);
    }
  });
}

const pdw::app::CommandRegistration reg{"render", 40, add};

}  // namespace
#endif  // PDW_HAS_RENDER
