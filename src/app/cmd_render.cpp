// `pdw render WALKER.json --out gait.mp4 [--seconds T | --steps N] [--fps 30] [--size 1280x720]
//  [--preset veryfast] [--crf 23] [--frames DIR] [--filmstrip FILE.png]`: the walker's video, PNG
// frames and/or filmstrip, whatever its model (commands/video_models.hpp); the work is
// commands::render_walker, this file defines the flags.
#if defined(PDW_HAS_RENDER)
#include "app/command_registry.hpp"
#include "app/field_flags.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/render.hpp"
#include "models/registry.hpp"

namespace {

void add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Simulate a walker of any model and draw it from its trajectory: MP4 video, PNG frames, filmstrip of a step");
  auto a = std::make_shared<pdw::commands::RenderRequest>();
  auto& job = a->job;
  pdw::app::add_walker_input(*cmd, a->walker, "WALKER",
                             "Walker file (JSON) of any model drawn from its trajectory: " + pdw::models::models_help() +
                                 " (the simplest walker records no trajectory between its heel strikes: it is not drawn)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--model", a->model, "A gene walker's model: ode (the ODE walker, default) or kneed (the exact model)")
      ->check(CLI::IsMember({"ode", "kneed"}));
  cmd->add_option("--out", job.mp4, "MP4 file to write (H.264, yuv420p, +faststart)");
  using pdw::render::max_video_time, pdw::render::max_filmstrip_tiles;
  const std::string longest = std::to_string(int(max_video_time));
  auto* secs = pdw::app::add_setting_flag(*cmd, "--seconds", job.seconds, pdw::app::video_seconds_setting("Simulated time to show"));
  auto* steps = pdw::app::add_setting_flag(
      *cmd, "--steps", job.steps,
      pdw::app::steps_setting("Simulate until this many heel strikes instead; a walker that has not taken them in " + longest +
                              " time units (the longest a video simulates) is an error"));
  secs->excludes(steps);
  cmd->add_option("--fps", job.render.fps, "Frames per simulated time unit")->capture_default_str();
  cmd->add_option("--size", a->size, "Frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd->add_option("--preset", job.render.preset, "libx264 preset")->capture_default_str();
  cmd->add_option("--crf", job.render.crf, "libx264 constant rate factor (0..51, lower = better)")->capture_default_str();
  cmd->add_option("--frames", job.frames_dir, "Also write every frame as a PNG into this folder");
  cmd->add_option("--filmstrip", job.filmstrip, "Write one step as a row of frames (PNG), heel and knee strikes marked");
  pdw::app::flag_sets_field(*cmd, "--out", "mp4");
  pdw::app::flag_sets_field(*cmd, "--frames", "frames_dir");
  pdw::app::add_setting_flag(*cmd, "--tiles", job.tiles, pdw::app::integer_setting(2, max_filmstrip_tiles, "", "Frames in the filmstrip"));
  cmd->add_option("--camera", a->camera, "follow (the camera moves with the hip) or fixed")->capture_default_str();
  cmd->add_option("--distance", job.render.camera.distance, "Camera distance (0 = automatic)")->capture_default_str();
  cmd->add_option("--elevation", job.render.camera.elevation_deg, "Camera elevation, degrees")->capture_default_str();
  cmd->add_option("--azimuth", job.render.camera.azimuth_deg, "Camera azimuth from the hinge axis, degrees")
      ->capture_default_str();
  cmd->add_option("--msaa", job.render.msaa_samples, "Anti-aliasing samples: 0, 2 or 4 (slower)")->capture_default_str();
  cmd->add_flag_callback("--no-shadow", [a] { a->shadow = false; }, "Do not draw the drop shadow");
  cmd->add_flag_callback("--no-overlay", [a] { a->overlay = false; }, "Do not print time and step count on the frames");
  cmd->callback([a] { pdw::commands::render_walker(*a, pdw::app::video_output(), pdw::app::note_printer("")); });
}

const pdw::app::CommandRegistration render_registration{"render", 40, add_render};

}  // namespace
#endif  // PDW_HAS_RENDER
