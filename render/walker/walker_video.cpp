#include "render/walker/walker_video.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "render/video/clip_frame.hpp"
#include "render/video/filmstrip.hpp"
#include "render/video/frame_renderer.hpp"
#include "render/video/png_codec.hpp"
#include "render/video/render_mp4.hpp"

namespace pdw::render {
namespace {

namespace fs = std::filesystem;

VideoMetadata metadata_for(const VideoWalk& walk, const RenderSettings& s, long frames) {
  const std::string encoding = std::to_string(s.width) + "x" + std::to_string(s.height) + " fps " + significant_text(s.fps, 10) + " " +
                               s.preset + " crf " + std::to_string(s.crf) + ", " + std::to_string(frames) + " frames";
  return {walk.tags(encoding)};
}

// The first fps × duration frames of the walk (at least one; frame k shows time k / fps) and its
// events, on a ground tilted by `slope`.
SceneClip video_clip(const VideoWalk& walk, double slope, double fps, double duration) {
  if (walk.frames.empty())
    throw std::runtime_error("the simulation recorded no frames" + (walk.reason.empty() ? "" : " (" + walk.reason + ")"));
  SceneClip clip;
  clip.slope = slope;
  clip.fps = fps;
  const auto frames = std::min<std::size_t>(walk.frames.size(), std::size_t(std::floor(duration * fps + 1e-6)));
  clip.frames.assign(walk.frames.begin(), walk.frames.begin() + long(std::max<std::size_t>(frames, 1)));
  clip.events = walk.events;
  return clip;
}

// The clip holds a whole step: two heel strikes by its last frame.
bool has_complete_step(const SceneClip& clip) {
  int heel = 0;
  for (const auto& e : clip.events)
    heel += e.kind == GaitEventKind::heel_strike && !clip.frames.empty() && e.time <= clip.frames.back().time;
  return heel >= 2;
}

void check_folder_writable(const fs::path& dir, const std::string& name) {
  if (!fs::is_directory(dir)) throw VideoJobError(field(name) + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw VideoJobError(field(name) + ": folder " + dir.string() + " is not writable");
}

fs::path folder_of(const fs::path& p) { return p.parent_path().empty() ? fs::path(".") : p.parent_path(); }

void write_png(const fs::path& path, const Image& image) {
  const auto png = encode_png(image);
  io::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

// A frame every 1/fps, for the simulated time asked for (and a frame more) or the steps.
VideoLimits video_limits(const VideoJob& job) {
  VideoLimits limits;
  limits.max_time = job.steps > 0 ? max_video_time : job.seconds + 2.0 / job.render.fps;
  limits.max_steps = job.steps;
  limits.frame_interval = 1.0 / job.render.fps;
  return limits;
}

}  // namespace

void check_video_job(const VideoJob& job) {
  try {
    validate(job.render);
  } catch (const std::invalid_argument& e) {
    throw VideoJobError(e.what());
  }
  if (job.mp4.empty() && job.frames_dir.empty() && job.filmstrip.empty())
    throw VideoJobError("nothing to write: give " + field("mp4") + " FILE.mp4, " + field("frames_dir") + " DIR and/or " + field("filmstrip") +
                        " FILE.png");
  // 0 was once taken for "the default" (10 time units) and NaN for anything: now neither passes.
  if (job.steps < 0 || (job.steps == 0 && !(job.seconds > 0 && std::isfinite(job.seconds))))
    throw VideoJobError("nothing to simulate: expected " + field("seconds") + " > 0 or " + field("steps") + " >= 1");
  if (job.steps == 0 && job.seconds > max_video_time)
    throw VideoJobError(field("seconds") + " = " + message_text(job.seconds) + ": expected at most " + message_text(max_video_time) +
                        " time units (a video keeps a scene for each of its frames)");
  if (!job.filmstrip.empty() && (job.tiles < 2 || job.tiles > max_filmstrip_tiles))
    throw VideoJobError(field("tiles") + " = " + std::to_string(job.tiles) + ": expected a whole number of filmstrip tiles in [2, " +
                        std::to_string(max_filmstrip_tiles) + "]");
  // Check every output before simulating.
  try {
    if (!job.mp4.empty()) preflight_mp4(job.mp4, job.render);
  } catch (const std::exception& e) {
    throw VideoJobError(field("mp4") + ": " + e.what());
  }
  if (!job.frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(job.frames_dir, ec);
    check_folder_writable(job.frames_dir, "frames_dir");
  }
  if (!job.filmstrip.empty()) check_folder_writable(folder_of(job.filmstrip), "filmstrip");
}

VideoClips simulate_video(const VideoJob& job) {
  const RenderSettings& s = job.render;
  if (!job.model.simulate) throw std::invalid_argument("simulate_video: the job has no model");
  const double seconds = job.steps > 0 ? 0.0 : job.seconds;
  VideoClips c;
  c.walk = job.model.simulate(video_limits(job));
  // The video lasts the simulated time asked for, or until the walker stopped walking.
  if (job.steps > 0 && c.walk.steps < job.steps && c.walk.outcome == "walking")
    throw StepsBeyondVideo(field("steps") + " = " + std::to_string(job.steps) + ": the walker took " + std::to_string(c.walk.steps) +
                           " steps in " + message_text(max_video_time) +
                           " time units, the longest a video simulates: ask for fewer steps, or for a length in time units");
  const double duration = job.steps > 0 ? c.walk.time : std::min(seconds, c.walk.time);
  c.clip = video_clip(c.walk, job.model.slope, s.fps, duration);
  return c;
}

void prepare_filmstrip(const VideoJob& job, VideoClips& c) {
  // The filmstrip shows the video's last complete step; a video too short to hold one gets its
  // filmstrip from a run continued until the third heel strike (so a frame follows the second).
  if (!has_complete_step(c.clip)) {
    VideoLimits longer = video_limits(job);
    longer.max_time = max_video_time;
    longer.max_steps = 3;
    const VideoWalk more = job.model.simulate(longer);
    c.strip_clip = video_clip(more, job.model.slope, job.render.fps, more.time);
  }
  // Still no complete step (the walker fell or stalled first): say so before rendering anything.
  try {
    choose_filmstrip_tiles(c.filmstrip_clip(), job.tiles);
  } catch (const std::invalid_argument& e) {
    throw NoCompleteStep(field("filmstrip") + ": " + e.what());
  }
}

void write_video_mp4(const VideoJob& job, const VideoClips& clips, const FrameProgress& progress) {
  const RenderSettings& s = job.render;
  render_mp4(clips.clip, s, metadata_for(clips.walk, s, long(clips.clip.frames.size())),
             job.mp4, progress);
}

namespace {

// A frame file of ours: frame_NNNNNN.png.
bool is_frame_file(const fs::path& name) {
  const std::string n = name.string();
  return n.size() == 16 && n.rfind("frame_", 0) == 0 && n.substr(12) == ".png" &&
         std::all_of(n.begin() + 6, n.begin() + 12, [](char c) { return c >= '0' && c <= '9'; });
}

void remove_earlier_frames(const fs::path& dir) {
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(dir))
    if (is_frame_file(entry.path().filename())) frames.push_back(entry.path());
  for (const auto& f : frames) fs::remove(f);
}

}  // namespace

void write_video_frames(const VideoJob& job, const VideoClips& clips, const FrameProgress& progress) {
  const RenderSettings& s = job.render;
  // The folder holds this render's frames and no others: an earlier render's frame_000030.png ..
  // would read as the continuation of a shorter one.
  const io::FolderLock lock(job.frames_dir);
  remove_earlier_frames(job.frames_dir);
  auto renderer = make_frame_renderer(s.width, s.height, s);
  Image image(s.width, s.height);
  for (std::size_t i = 0; i < clips.clip.frames.size(); ++i) {
    draw_clip_frame(*renderer, clips.clip, i, s, image.rgba.data());
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.png", i);
    write_png(fs::path(job.frames_dir) / name, image);
    if (progress) progress(long(i + 1), long(clips.clip.frames.size()));
  }
}

void write_video_filmstrip(const VideoJob& job, const VideoClips& clips) {
  FilmstripSettings strip;
  strip.tiles = job.tiles;
  try {
    write_png(job.filmstrip, render_filmstrip(clips.filmstrip_clip(), job.render, strip));
  } catch (const std::invalid_argument& e) {
    throw NoCompleteStep(field("filmstrip") + ": " + e.what());
  }
}

void make_video(const VideoJob& job, const std::function<FrameProgress(const std::string& what)>& progress,
                std::ostream& out, std::ostream& err) {
  const RenderSettings& s = job.render;
  const auto t0 = std::chrono::steady_clock::now();
  // A frames folder another pdw writes is refused before the simulation (io::FolderInUse).
  std::optional<io::FolderLock> frames_lock;
  if (!job.frames_dir.empty()) frames_lock.emplace(job.frames_dir);
  VideoClips clips = simulate_video(job);
  const VideoWalk& walk = clips.walk;
  err << "simulated " << walk.time << " time units: " << walk.outcome << ", " << walk.steps << " steps"
      << (walk.reason.empty() ? "" : " (" + walk.reason + ")") << "\n";
  if (!job.filmstrip.empty()) prepare_filmstrip(job, clips);
  if (!renderer_draws()) err << "warning: this pdw was built without OSMesa; frames are blank\n";
  const auto frames = clips.clip.frames.size();
  if (!job.mp4.empty()) {
    write_video_mp4(job, clips, progress("render " + job.mp4));
    out << "wrote " << job.mp4 << ": " << frames << " frames, " << s.width << "x" << s.height << " at " << s.fps << " fps ("
        << frames / s.fps << " time units), H.264 " << s.preset << " crf " << s.crf << "\n";
  }
  if (!job.frames_dir.empty()) {
    write_video_frames(job, clips, progress("frames " + job.frames_dir));
    out << "wrote " << frames << " PNG frames to " << job.frames_dir << "\n";
  }
  if (!job.filmstrip.empty()) {
    write_video_filmstrip(job, clips);
    out << "wrote " << job.filmstrip << ": " << job.tiles << " frames of the last complete step"
        << (clips.strip_clip.frames.empty() ? "" : " of a run continued past the video to 3 heel strikes") << "\n";
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out << "took " << std::round(took * 100) / 100 << " s\n";
}

}  // namespace pdw::render
