#include "render/video/render_mp4.hpp"

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/number_text.hpp"
#include "render/video/clip_frame.hpp"
#include "render/video/frame_queue.hpp"
#include "render/video/frame_renderer.hpp"
#include "render/video/image.hpp"

namespace pdw::render {

void validate_clip(const SceneClip& clip, const RenderSettings& settings) {
  validate(settings);
  if (clip.frames.empty()) throw std::invalid_argument("render: the clip has no frames");
  if (std::abs(clip.fps - settings.fps) > 1e-9 * settings.fps)
    throw std::invalid_argument("render: the clip was sampled at " + message_text(clip.fps) +
                                " frames per time unit but the video is set to fps " + message_text(settings.fps));
}

void preflight_mp4(const std::filesystem::path& path, const RenderSettings& settings) {
  validate(settings);
  VideoEncoder probe(path, {settings.width, settings.height, settings.fps, settings.preset, settings.crf, settings.encoder_threads}, {});
}  // the unfinished encoder removes its temporary file

void render_mp4(const SceneClip& clip, const RenderSettings& settings, const VideoMetadata& metadata,
                const std::filesystem::path& path, const Progress& progress) {
  validate_clip(clip, settings);
  VideoEncoder encoder(path, {settings.width, settings.height, settings.fps, settings.preset, settings.crf, settings.encoder_threads},
                       metadata);
  auto renderer = make_frame_renderer(settings.width, settings.height, settings);

  std::vector<Image> pool(std::size_t(settings.queue_frames), Image(settings.width, settings.height));
  FrameQueue<std::size_t> free_buffers, full_buffers;
  for (std::size_t i = 0; i < pool.size(); ++i) free_buffers.push(i);

  std::exception_ptr encode_error;
  std::thread encode_thread([&] {
    try {
      while (auto slot = full_buffers.pop()) {
        encoder.add_frame(pool[*slot].rgba.data());
        free_buffers.push(*slot);
      }
    } catch (...) {
      encode_error = std::current_exception();
      free_buffers.close();  // wakes the render loop, which then stops
    }
  });

  std::exception_ptr render_error;
  try {
    const long total = long(clip.frames.size());
    for (long i = 0; i < total; ++i) {
      const auto slot = free_buffers.pop();
      if (!slot) break;  // the encoder failed
      draw_clip_frame(*renderer, clip, std::size_t(i), settings, pool[*slot].rgba.data());
      full_buffers.push(*slot);
      if (progress) progress(i + 1, total);
    }
  } catch (...) {
    render_error = std::current_exception();
  }
  full_buffers.close();
  encode_thread.join();
  if (render_error) std::rethrow_exception(render_error);
  if (encode_error) std::rethrow_exception(encode_error);
  if (encoder.frames_written() != long(clip.frames.size()))
    throw std::runtime_error("render: encoded " + std::to_string(encoder.frames_written()) + " of " +
                             std::to_string(clip.frames.size()) + " frames");
  encoder.finish();
}

}  // namespace pdw::render
