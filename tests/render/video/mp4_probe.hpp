#pragma once
// Reads an MP4 back with libavformat/libavcodec for the tests: what a player would see.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "render/video/image.hpp"

namespace pdw::render::testing {

struct Mp4Probe {
  std::string codec;        // e.g. "h264"
  std::string pix_fmt;      // e.g. "yuv420p"
  int width = 0, height = 0;
  long decoded_frames = 0;  // frames actually decoded, not the container's claim
  double duration = 0.0;    // seconds, from the stream (frames / fps for a correct file)
  double fps = 0.0;
  std::string color_space, color_range, chroma_location;  // the stream's tags, e.g. "smpte170m", "tv", "center"
  std::map<std::string, std::string> metadata;
  std::vector<Image> frames;  // decoded frames as RGBA, when asked for
};

Mp4Probe probe_mp4(const std::filesystem::path& path, bool keep_frames = false);

}  // namespace pdw::render::testing
