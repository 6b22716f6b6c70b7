#include "render/video/render_settings.hpp"

#include "core/number_text.hpp"
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdw::render {
namespace {

void require(bool ok, const std::string& field, const std::string& value, const std::string& expected) {
  if (!ok) throw std::invalid_argument("render setting " + field + " = " + value + ": expected " + expected);
}

// The shortest text that reads back as `v` (1e+308, not std::to_string's 309 digits).
std::string text(double v) { return message_text(v); }

}  // namespace

double render_memory_bytes(const RenderSettings& s) {
  const double pixels = double(s.width) * double(s.height);
  return 120e6 + pixels * (4.0 * s.queue_frames + 41.0 + 8.0 * s.msaa_samples);
}

void validate(const RenderSettings& s) {
  require(s.width >= 16 && s.width <= 8192 && s.width % 2 == 0, "width", std::to_string(s.width),
          "an even number of pixels in [16, 8192]");
  require(s.height >= 16 && s.height <= 8192 && s.height % 2 == 0, "height", std::to_string(s.height),
          "an even number of pixels in [16, 8192]");
  require(std::isfinite(s.fps) && s.fps > 0 && s.fps <= 1000, "fps", text(s.fps), "in (0, 1000]");
  require(s.crf >= 0 && s.crf <= 51, "crf", std::to_string(s.crf), "an integer in [0, 51]");
  require(s.encoder_threads >= 0 && s.encoder_threads <= 64, "encoder_threads", std::to_string(s.encoder_threads),
          "in [0, 64] (0 = automatic)");
  require(!s.preset.empty(), "preset", "\"\"", "a libx264 preset such as veryfast");
  require(s.msaa_samples == 0 || s.msaa_samples == 2 || s.msaa_samples == 4, "msaa_samples",
          std::to_string(s.msaa_samples), "0, 2 or 4");
  require(s.queue_frames >= 2 && s.queue_frames <= 64, "queue_frames", std::to_string(s.queue_frames),
          "in [2, 64]");
  const double memory = render_memory_bytes(s);
  require(memory <= max_render_memory_bytes, "width x height",
          std::to_string(s.width) + "x" + std::to_string(s.height) + " (msaa_samples " + std::to_string(s.msaa_samples) +
              ", queue_frames " + std::to_string(s.queue_frames) + ")",
          "a render within the memory limit of " + significant_text(max_render_memory_bytes / 1e9, 3) + " GB, but it needs about " +
              significant_text(memory / 1e9, 3) + " GB: use a smaller size or fewer samples");
  const auto& c = s.camera;
  require(std::isfinite(c.distance) && c.distance >= 0, "camera.distance", text(c.distance),
          ">= 0 (0 = automatic)");
  require(std::isfinite(c.elevation_deg) && std::abs(c.elevation_deg) < 89, "camera.elevation_deg",
          text(c.elevation_deg), "in (-89, 89)");
  require(std::isfinite(c.azimuth_deg) && std::abs(c.azimuth_deg) < 89, "camera.azimuth_deg",
          text(c.azimuth_deg), "in (-89, 89)");
  require(std::isfinite(c.fov_y_deg) && c.fov_y_deg > 1 && c.fov_y_deg < 150, "camera.fov_y_deg",
          text(c.fov_y_deg), "in (1, 150)");
  require(std::isfinite(c.target_height), "camera.target_height", text(c.target_height), "finite");
}

}  // namespace pdw::render
