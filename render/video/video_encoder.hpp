#pragma once
// H.264 MP4 writing in-process with libavcodec/libavformat (libx264, yuv420p converted by libyuv,
// +faststart so browsers can play before the whole file arrives).  The file appears under its
// final name only when finish() succeeds; until then it lives under a temporary name beside it,
// removed if the encoder is destroyed unfinished.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pdw::render {

// Free-form key/value tags written into the MP4 (the walker's parameters, its gait summary...).
struct VideoMetadata {
  std::vector<std::pair<std::string, std::string>> tags;
};

struct EncoderSettings {
  int width = 1280, height = 720;  // even
  double fps = 30.0;
  std::string preset = "veryfast";
  int crf = 23;
  int threads = 0;        // libx264 threads; 0 = libx264's own choice (1.5 x cores)
};

class VideoEncoder {
 public:
  // Finds libx264, opens it with the preset and crf, and creates the temporary output file, so a
  // missing encoder, a bad preset or an unwritable path throws std::runtime_error before any frame.
  VideoEncoder(const std::filesystem::path& path, const EncoderSettings& settings, const VideoMetadata& metadata);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One RGBA frame, width*height*4 bytes, rows from the top.
  void add_frame(const std::uint8_t* rgba);
  // Flushes the encoder, writes the index at the front and renames the file to its final name.
  void finish();
  long frames_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The temporary name a video is written under before it is renamed to `path`.
std::filesystem::path partial_path_for(const std::filesystem::path& path);

}  // namespace pdw::render
