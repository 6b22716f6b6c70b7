#include "mp4_probe.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>

namespace pdw::render::testing {

Mp4Probe probe_mp4(const std::filesystem::path& path, bool keep_frames) {
  Mp4Probe out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("probe: cannot open " + path.string());
  avformat_find_stream_info(fmt, nullptr);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (si < 0) throw std::runtime_error("probe: no video stream in " + path.string());
  AVStream* st = fmt->streams[si];
  const AVDictionaryEntry* e = nullptr;
  while ((e = av_dict_get(fmt->metadata, "", e, AV_DICT_IGNORE_SUFFIX))) out.metadata[e->key] = e->value;
  const AVCodec* dec = avcodec_find_decoder(st->codecpar->codec_id);
  out.codec = avcodec_get_name(st->codecpar->codec_id);
  out.width = st->codecpar->width;
  out.height = st->codecpar->height;
  out.pix_fmt = av_get_pix_fmt_name(AVPixelFormat(st->codecpar->format));
  out.fps = av_q2d(st->avg_frame_rate);
  out.duration = st->duration * av_q2d(st->time_base);
  auto name = [](const char* n) { return std::string(n ? n : "unknown"); };
  out.color_space = name(av_color_space_name(st->codecpar->color_space));
  out.color_range = name(av_color_range_name(st->codecpar->color_range));
  out.chroma_location = name(av_chroma_location_name(st->codecpar->chroma_location));
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  avcodec_open2(ctx, dec, nullptr);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto take = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      ++out.decoded_frames;
      if (keep_frames) {
        sws = sws_getCachedContext(sws, frame->width, frame->height, AVPixelFormat(frame->format), frame->width,
                                   frame->height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
        Image img(frame->width, frame->height);
        std::uint8_t* dst[1] = {img.rgba.data()};
        const int stride[1] = {4 * img.width};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
        out.frames.push_back(std::move(img));
      }
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == si) avcodec_send_packet(ctx, pkt);
    av_packet_unref(pkt);
    take();
  }
  avcodec_send_packet(ctx, nullptr);
  take();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return out;
}

}  // namespace pdw::render::testing
