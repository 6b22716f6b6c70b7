#if defined(PDW_HAS_RENDER)
#include "app/walker_video.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/terminal.hpp"
#include "render/video/frame_renderer.hpp"

namespace pdw::app {
namespace {

// Progress on a terminal: one line rewritten in place; otherwise a plain line every tenth.
render::FrameProgress progress_printer(const std::string& what) {
  auto out = std::make_shared<Progress>();
  auto last_tenth = std::make_shared<long>(-1);
  return [out, what, last_tenth](long done, long total) {
    // A terminal line every 5 frames; in a log, a line every tenth of the clip.
    const long tenth = done * 10 / total;
    if (out->on_terminal() ? (done % 5 == 0 || done == total) : tenth != *last_tenth) {
      *last_tenth = tenth;
      out->update(what + ": frame " + std::to_string(done) + "/" + std::to_string(total));
    }
    if (done == total) out->done();
  };
}

}  // namespace

void check_video_job(const VideoJob& job) {
  try {
    render::check_video_job(job);
  } catch (const render::VideoJobError& e) {
    throw CommandFailed(e.what(), 2);
  }
}

void make_video(const VideoJob& job) {
  const render::RenderSettings& s = job.render;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    render::VideoClips clips = render::simulate_video(job);
    const SimResult& result = clips.result;
    std::cerr << "simulated " << result.sim_time << " time units: " << to_string(result.outcome) << ", "
              << result.steps << " steps" << (result.reason.empty() ? "" : " (" + result.reason + ")") << "\n";
    if (!job.filmstrip.empty()) render::prepare_filmstrip(job, clips);
    if (!render::renderer_draws()) std::cerr << "warning: this pdw was built without OSMesa; frames are blank\n";
    const auto frames = clips.clip.frames.size();
    if (!job.mp4.empty()) {
      render::write_video_mp4(job, clips, progress_printer("render " + job.mp4));
      std::cout << "wrote " << job.mp4 << ": " << frames << " frames, " << s.width << "x" << s.height << " at " << s.fps
                << " fps (" << frames / s.fps << " time units), H.264 " << s.preset << " crf " << s.crf << "\n";
    }
    if (!job.frames_dir.empty()) {
      render::write_video_frames(job, clips, progress_printer("frames " + job.frames_dir));
      std::cout << "wrote " << frames << " PNG frames to " << job.frames_dir << "\n";
    }
    if (!job.filmstrip.empty()) {
      render::write_video_filmstrip(job, clips);
      std::cout << "wrote " << job.filmstrip << ": " << job.tiles << " frames of the last complete step"
                << (clips.strip_clip.frames.empty() ? "" : " of a run continued past the video to 3 heel strikes") << "\n";
    }
  } catch (const render::NoCompleteStep& e) {
    throw CommandFailed(e.what(), 1);
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "took " << std::round(took * 100) / 100 << " s\n";
}

}  // namespace pdw::app
#endif  // PDW_HAS_RENDER
