#pragma once
// Everything that decides how a clip looks and is encoded, as one plain struct with defaults.
// Lengths are in the walker's units, angles in degrees (they come from the command line).

#include <limits>
#include <string>

namespace pdw::render {

enum class CameraMode {
  follow,  // the camera slides down the slope with the hip (the walker stays in the middle)
  fixed,   // the camera stays put; the walker crosses the picture from left to right
};

struct CameraSettings {
  CameraMode mode = CameraMode::follow;
  double distance = 0.0;          // from the target; 0 = automatic (3.2 x the starting hip height)
  double elevation_deg = 8.0;     // above the picture's horizontal (the true horizontal, not the slope)
  double azimuth_deg = 0.0;       // about the picture's vertical; 0 = looking along the hinge axis
  double fov_y_deg = 35.0;        // vertical field of view
  double target_height = 0.5;     // look-at height as a fraction of the starting hip height
  // Fixed mode only: look at this distance down the slope (y); NaN = halfway along the hip's path.
  double fixed_y = std::numeric_limits<double>::quiet_NaN();
};

struct RenderSettings {
  int width = 1280;               // pixels, even (H.264 with yuv420p needs even sizes)
  int height = 720;
  double fps = 30.0;              // frames per simulated time unit; the clip must be sampled at this rate
  std::string preset = "veryfast";  // libx264 preset
  int crf = 23;                   // libx264 constant rate factor, 0..51
  int encoder_threads = 0;        // libx264 threads; 0 = its own choice
  int msaa_samples = 0;           // 0 = off, 2 or 4 (llvmpipe's maximum); costs ~3x render time at 4
  bool shadow = true;             // planar drop shadow on the ground
  bool overlay = true;            // time and step count in the top-left corner
  int queue_frames = 4;           // frame buffers shared by the render and encode threads
  CameraSettings camera;
};

// The memory a render with these settings takes, in bytes, as measured (maximum resident size of
// `pdw render --seconds 0.1` at 1280x720 and 2560x1440, MSAA 0 and 4, docs/reliability.md): about
// 120 MB, plus per pixel 4 bytes for each queued frame, 41 for the rest of the pipeline (the
// renderer's buffers, colour conversion, x264's frames) and 8 for each MSAA sample.
double render_memory_bytes(const RenderSettings& settings);
// What validate lets a render take: 8192x8192 at MSAA 4 took 5.6 GB for 3 frames.
inline constexpr double max_render_memory_bytes = 2.0 * 1024 * 1024 * 1024;

// Throws std::invalid_argument naming the field, its value and what was expected, and for a
// size, sample count and queue whose render_memory_bytes exceed max_render_memory_bytes.
void validate(const RenderSettings& settings);

}  // namespace pdw::render
