#pragma once
// The pictures of one walker, what `pdw render` and `pdw run` make: the walker's model simulated
// with a scene snapshot every 1/fps (VideoModel), drawn by render/video as an H.264 MP4 with the walker and
// its gait summary in the metadata, as PNG frames, and/or as a filmstrip of one step.  The
// command line checks the job, then simulates, then writes each output, and says what it did.

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/field_error.hpp"
#include "render/video/render_settings.hpp"
#include "core/scene.hpp"

namespace pdw::render {

// A model's walk as a video shows it.
struct VideoWalk {
  std::vector<SceneSnapshot> frames;  // frame k at time k × the frame interval
  std::vector<GaitEventMark> events;  // heel strikes, knee strikes (the filmstrip marks them)
  std::string outcome = "walking";    // sim/outcome.hpp's words
  std::string reason;
  int steps = 0;                      // heel strikes
  double time = 0.0;                  // simulated
  // The MP4's metadata given the encoding (`render`: "960x540 fps 30 veryfast crf 23, 900 frames").
  std::function<std::vector<std::pair<std::string, std::string>>(const std::string& render)> tags;
};

// How long to walk (0 = no limit; not both) and how often to draw.
struct VideoLimits {
  int max_steps = 0;
  double max_time = 0.0;
  double frame_interval = 0.0;
};

// What a video shows: a model, simulated with a frame every limits.frame_interval, on a ground
// tilted by `slope`.  The commands make one per model (commands/video_models.hpp); this file knows
// none of them.
struct VideoModel {
  double slope = 0.0;  // rad
  std::function<VideoWalk(const VideoLimits&)> simulate;
};

// The longest walk a video simulates (time units, by seconds or by steps) and the most tiles of
// a filmstrip: each frame keeps a scene snapshot and each tile is drawn side by side, so these
// bound the memory a job takes.  check_video_job refuses more before anything is simulated.
inline constexpr double max_video_time = 600.0;
inline constexpr int max_filmstrip_tiles = 64;

struct VideoJob {
  VideoModel model;
  RenderSettings render;
  double seconds = 10.0;     // simulated time shown (at most max_video_time), or
  int steps = 0;             // simulate until this many heel strikes instead (0 = by seconds), within max_video_time
  std::string mp4;           // files to write; empty = not wanted
  std::string frames_dir;
  std::string filmstrip;
  int tiles = 8;             // frames in the filmstrip, [2, max_filmstrip_tiles]
};

// A job that cannot run (bad settings, nothing to write, an output that cannot be written); the
// message names the job's field (mp4, frames_dir, filmstrip) where there is one.
struct VideoJobError : FieldError {
  using FieldError::FieldError;
};
// A job by steps whose walker had not taken them when the walk reached max_video_time.
struct StepsBeyondVideo : std::runtime_error, NamesFields {
  explicit StepsBeyondVideo(const Message& what) : std::runtime_error(what.text()), NamesFields(what) {}
};
// A filmstrip of a walker that never completes a step (it fell or stalled first).
struct NoCompleteStep : std::runtime_error, NamesFields {
  explicit NoCompleteStep(const Message& what) : std::runtime_error(what.text()), NamesFields(what) {}
};

// Everything that can fail before the simulation: the settings, and that every output can be
// written (creates the frames folder).  The model may still be empty (`pdw run` checks its job
// before it has evolved the walker).  Throws VideoJobError.
void check_video_job(const VideoJob& job);

struct VideoClips {
  VideoWalk walk;        // the simulation shown
  SceneClip clip;        // its frames, one per 1/fps
  SceneClip strip_clip;  // the filmstrip's, when the video holds no complete step (else empty)
  const SceneClip& filmstrip_clip() const { return strip_clip.frames.empty() ? clip : strip_clip; }
};

// Simulates the job's model for the video (std::invalid_argument when it has none); throws
// StepsBeyondVideo, before anything is drawn, when a job by steps ends at max_video_time short of them.
VideoClips simulate_video(const VideoJob& job);
// For a filmstrip: checks that the clips hold a complete step to show, continuing the walk to the
// third heel strike when the video is too short to hold one (strip_clip), and throws
// NoCompleteStep, before anything is drawn, when there is none.
void prepare_filmstrip(const VideoJob& job, VideoClips& clips);

using FrameProgress = std::function<void(long done, long total)>;

// Each output of the job, from the clips simulate_video made.  Files are written atomically.
void write_video_mp4(const VideoJob& job, const VideoClips& clips, const FrameProgress& progress);
// The frames folder is locked (io::FolderLock: io::FolderInUse when another pdw writes it) and
// holds this render's frame_NNNNNN.png only: an earlier render's are removed first.
void write_video_frames(const VideoJob& job, const VideoClips& clips, const FrameProgress& progress);
void write_video_filmstrip(const VideoJob& job, const VideoClips& clips);  // NoCompleteStep as above

// The whole job after check_video_job: simulates, prepares the filmstrip, writes each output asked
// for with `progress(what)` following its frames.  Says on `out` what it wrote and how long it
// took, and on `err` what was simulated and that frames are blank without OSMesa.  Throws
// NoCompleteStep as prepare_filmstrip.
void make_video(const VideoJob& job, const std::function<FrameProgress(const std::string& what)>& progress,
                std::ostream& out, std::ostream& err);

}  // namespace pdw::render
