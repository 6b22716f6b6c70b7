#include "render/video/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}
#include <libyuv/convert.h>

#include <optional>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "core/exclusive_file.hpp"
#include "core/interrupt_cleanup.hpp"

namespace pdw::render {
namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

std::filesystem::path partial_path_for(const std::filesystem::path& path) {
  auto name = path.filename().string();
  return path.parent_path() / ("." + name + ".partial-" + std::to_string(::getpid()));
}

struct VideoEncoder::Impl {
  std::filesystem::path final_path, temp_path;
  std::optional<CleanupOnInterrupt> cleanup;  // temp_path, removed if the process is interrupted
  EncoderSettings settings;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  long frames = 0;
  bool file_open = false, finished = false;

  void fail(const std::string& what, int code) const {
    throw std::runtime_error("video " + final_path.string() + ": " + what + (code ? ": " + av_error(code) : ""));
  }

  void drain() {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) {
        // avio holds what it is given and records a failed write (a full disk) without saying so;
        // flushing after every frame's packets makes such a failure stop the render at once,
        // not after the rest of the video was rendered and encoded for nothing.
        avio_flush(format->pb);
        if (format->pb->error < 0) fail("writing the file failed", format->pb->error);
        return;
      }
      if (r < 0) fail("encoding failed", r);
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(format, packet);  // takes the packet's reference
      if (w < 0) fail("writing a packet failed", w);
    }
  }

  ~Impl() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (file_open) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished && !temp_path.empty()) {
      std::error_code ec;
      std::filesystem::remove(temp_path, ec);
    }
  }
};

VideoEncoder::VideoEncoder(const std::filesystem::path& path, const EncoderSettings& s, const VideoMetadata& metadata)
    : impl_(std::make_unique<Impl>()) {
  av_log_set_level(AV_LOG_ERROR);
  Impl& m = *impl_;
  m.final_path = path;
  m.settings = s;
  if (s.width <= 0 || s.height <= 0 || s.width % 2 || s.height % 2)
    m.fail("size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " must be positive and even", 0);
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (!x264) m.fail("the H.264 encoder libx264 is not available in this libavcodec", 0);
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::is_directory(dir)) m.fail("folder " + dir.string() + " does not exist", 0);

  m.codec = avcodec_alloc_context3(x264);
  m.codec->width = s.width;
  m.codec->height = s.height;
  const AVRational rate = av_d2q(s.fps, 100000);
  m.codec->framerate = rate;
  m.codec->time_base = av_inv_q(rate);
  m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  m.codec->thread_count = s.threads;
  m.codec->color_range = AVCOL_RANGE_MPEG;
  // What libyuv's RGBA -> I420 produces: BT.601 coefficients, limited range, each chroma sample the
  // mean of a 2x2 block of pixels (so sited at the block's centre).
  m.codec->colorspace = AVCOL_SPC_SMPTE170M;
  m.codec->color_primaries = AVCOL_PRI_SMPTE170M;
  m.codec->color_trc = AVCOL_TRC_SMPTE170M;
  m.codec->chroma_sample_location = AVCHROMA_LOC_CENTER;
  AVDictionary* options = nullptr;
  av_dict_set(&options, "preset", s.preset.c_str(), 0);
  av_dict_set(&options, "crf", std::to_string(s.crf).c_str(), 0);

  m.temp_path = partial_path_for(path);
  // The partial file is made here, exclusively (a link planted under its name is removed, not
  // followed), and libav opens it through its file protocol by name: "file:" so that a name with
  // a colon ("x:y.mp4") is a file, never another protocol's URL.
  try {
    ::close(create_exclusively(m.temp_path));
  } catch (const std::runtime_error& e) {
    m.fail(e.what(), 0);
  }
  m.cleanup.emplace(m.temp_path.native());
  const std::string url = "file:" + m.temp_path.string();
  int r = avformat_alloc_output_context2(&m.format, nullptr, "mp4", url.c_str());
  if (r < 0 || !m.format) m.fail("no mp4 muxer", r);
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  r = avcodec_open2(m.codec, x264, &options);
  const AVDictionaryEntry* unused = av_dict_get(options, "", nullptr, AV_DICT_IGNORE_SUFFIX);
  const std::string unused_key = unused ? unused->key : "";
  av_dict_free(&options);
  if (r < 0) m.fail("libx264 rejected preset \"" + s.preset + "\" / crf " + std::to_string(s.crf), r);
  if (!unused_key.empty()) m.fail("libx264 does not take option " + unused_key, 0);

  m.stream = avformat_new_stream(m.format, nullptr);
  avcodec_parameters_from_context(m.stream->codecpar, m.codec);
  m.stream->time_base = m.codec->time_base;
  m.stream->avg_frame_rate = rate;
  for (const auto& [key, value] : metadata.tags) av_dict_set(&m.format->metadata, key.c_str(), value.c_str(), 0);

  r = avio_open(&m.format->pb, url.c_str(), AVIO_FLAG_WRITE);
  if (r < 0) m.fail("cannot write " + m.temp_path.string(), r);
  m.file_open = true;
  AVDictionary* mux = nullptr;
  // use_metadata_tags keeps arbitrary keys (the mp4 muxer otherwise keeps only iTunes-style ones).
  av_dict_set(&mux, "movflags", "+faststart+use_metadata_tags", 0);
  r = avformat_write_header(m.format, &mux);
  av_dict_free(&mux);
  if (r < 0) m.fail("cannot write the mp4 header", r);

  m.frame = av_frame_alloc();
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = s.width;
  m.frame->height = s.height;
  r = av_frame_get_buffer(m.frame, 0);
  if (r < 0) m.fail("cannot allocate a frame", r);
  m.packet = av_packet_alloc();
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add_frame(const std::uint8_t* rgba) {
  Impl& m = *impl_;
  if (m.finished) m.fail("add_frame after finish", 0);
  int r = av_frame_make_writable(m.frame);
  if (r < 0) m.fail("frame not writable", r);
  // libyuv names formats by the 32-bit word, little-endian: its "ABGR" is the bytes R, G, B, A.
  // A quarter of swscale's CPU time for the same frame (docs/results/benchmarks.md, 2026-12-24).
  r = libyuv::ABGRToI420(rgba, 4 * m.settings.width, m.frame->data[0], m.frame->linesize[0], m.frame->data[1],
                         m.frame->linesize[1], m.frame->data[2], m.frame->linesize[2], m.settings.width,
                         m.settings.height);
  if (r != 0) m.fail("libyuv cannot convert the RGBA frame to yuv420p", 0);
  m.frame->pts = m.frames++;
  r = avcodec_send_frame(m.codec, m.frame);
  if (r < 0) m.fail("libx264 refused a frame", r);
  m.drain();
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  int r = avcodec_send_frame(m.codec, nullptr);
  if (r < 0) m.fail("flushing libx264 failed", r);
  m.drain();
  r = av_write_trailer(m.format);
  if (r < 0) m.fail("writing the mp4 index failed", r);
  r = avio_closep(&m.format->pb);
  m.file_open = false;
  if (r < 0) m.fail("closing " + m.temp_path.string() + " failed", r);
  std::error_code ec;
  std::filesystem::rename(m.temp_path, m.final_path, ec);
  if (ec) m.fail("cannot rename " + m.temp_path.string() + " to the final name: " + ec.message(), 0);
  sync_folder(m.final_path.parent_path());
  m.finished = true;
}

long VideoEncoder::frames_written() const { return impl_->frames; }

}  // namespace pdw::render
