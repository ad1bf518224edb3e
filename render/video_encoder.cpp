// The only translation unit that talks to FFmpeg's libraries.
#include "render/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cmath>

namespace stylet {
namespace {

std::string errorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check(int code, const std::string& what) {
  if (code < 0) throw VideoError(what + ": " + errorText(code));
}

}  // namespace

struct VideoEncoder::Codec {
  AVFormatContext* format = nullptr;
  AVCodecContext* context = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  int input_width = 0, input_height = 0;
  bool header_written = false;

  ~Codec() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&context);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends a frame (or nullptr to flush) and writes every packet the encoder gives back.
  void encode(AVFrame* input) {
    check(avcodec_send_frame(context, input), "video: encoding a frame failed");
    while (true) {
      const int received = avcodec_receive_packet(context, packet);
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
      check(received, "video: encoding a frame failed");
      av_packet_rescale_ts(packet, context->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "video: writing a frame failed");
    }
  }
};

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height,
                           const VideoSettings& settings)
    : file_(file), codec_(std::make_unique<Codec>()) {
  if (width < 16 || height < 16) throw VideoError("video: frames must be at least 16x16 px");
  if (!(settings.frames_per_second > 0.0 && settings.frames_per_second <= 1000.0))
    throw VideoError("video: frame rate must be above 0 and at most 1000 frames/s");
  av_log_set_level(AV_LOG_ERROR);  // x264 reports its settings at the info level
  partial_ = file;
  partial_ += ".partial.mp4";
  Codec& c = *codec_;
  c.input_width = width;
  c.input_height = height;
  check(avformat_alloc_output_context2(&c.format, nullptr, "mp4", partial_.c_str()), "video: no MP4 muxer");
  const AVCodec* h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!h264) throw VideoError("video: this FFmpeg has no H.264 encoder (install libavcodec with libx264)");
  c.stream = avformat_new_stream(c.format, nullptr);
  c.context = avcodec_alloc_context3(h264);
  c.frame = av_frame_alloc();
  c.packet = av_packet_alloc();
  if (!c.stream || !c.context || !c.frame || !c.packet) throw VideoError("video: out of memory");
  const AVRational rate = av_d2q(settings.frames_per_second, 100000);
  c.context->width = width & ~1;
  c.context->height = height & ~1;
  c.context->time_base = av_inv_q(rate);
  c.context->framerate = rate;
  c.context->pix_fmt = AV_PIX_FMT_YUV420P;
  c.context->gop_size = std::max(1, static_cast<int>(std::lround(settings.frames_per_second)));
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER) c.context->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(c.context->priv_data, "preset", "veryfast", 0);
  av_opt_set_int(c.context->priv_data, "crf", settings.quality_crf, 0);
  check(avcodec_open2(c.context, h264, nullptr), "video: cannot open the H.264 encoder");
  check(avcodec_parameters_from_context(c.stream->codecpar, c.context), "video: stream parameters");
  c.stream->time_base = c.context->time_base;
  c.stream->avg_frame_rate = rate;
  check(avio_open(&c.format->pb, partial_.c_str(), AVIO_FLAG_WRITE),
        "video: cannot create " + partial_.string());
  // The index before the frames ("faststart"): a player starts before the file is whole, and a copy cut short
  // still says how many frames it should have.
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  const int written = avformat_write_header(c.format, &options);
  av_dict_free(&options);
  check(written, "video: cannot write the MP4 header");
  c.header_written = true;
  c.frame->format = c.context->pix_fmt;
  c.frame->width = c.context->width;
  c.frame->height = c.context->height;
  check(av_frame_get_buffer(c.frame, 0), "video: frame buffer");
  c.scaler = sws_getContext(c.context->width, c.context->height, AV_PIX_FMT_RGB24, c.context->width,
                            c.context->height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!c.scaler) throw VideoError("video: no RGB to YUV converter");
}

VideoEncoder::~VideoEncoder() {
  if (finished_) return;
  codec_.reset();  // closes the file before it is removed
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
}

void VideoEncoder::addFrame(const RgbImage& image) {
  Codec& c = *codec_;
  if (finished_) throw VideoError("video: frame added after finish()");
  if (image.width != c.input_width || image.height != c.input_height)
    throw VideoError("video: frame of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " px, the video is " + std::to_string(c.input_width) + "x" +
                     std::to_string(c.input_height));
  check(av_frame_make_writable(c.frame), "video: frame buffer");
  const std::uint8_t* source[1] = {image.pixels.data()};
  const int stride[1] = {3 * image.width};
  sws_scale(c.scaler, source, stride, 0, c.context->height, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_;
  c.encode(c.frame);
  ++frames_;
}

void VideoEncoder::finish() {
  Codec& c = *codec_;
  if (finished_) return;
  if (frames_ == 0) throw VideoError("video: no frames");
  c.encode(nullptr);
  check(av_write_trailer(c.format), "video: cannot write the MP4 trailer");
  check(avio_closep(&c.format->pb), "video: cannot close " + partial_.string());
  std::error_code ec;
  std::filesystem::rename(partial_, file_, ec);
  if (ec)
    throw VideoError("video: cannot move " + partial_.string() + " to " + file_.string() + ": " +
                     ec.message());
  finished_ = true;
}

VideoFacts probeVideo(const std::filesystem::path& file) {
  AVFormatContext* format = nullptr;
  check(avformat_open_input(&format, file.c_str(), nullptr, nullptr), "video: cannot open " + file.string());
  struct Closer {
    AVFormatContext** format;
    AVCodecContext* context = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    ~Closer() {
      av_packet_free(&packet);
      av_frame_free(&frame);
      avcodec_free_context(&context);
      avformat_close_input(format);
    }
  } closer{&format};
  check(avformat_find_stream_info(format, nullptr), "video: no stream information in " + file.string());
  const AVCodec* decoder = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  check(index, "video: no video stream in " + file.string());
  const AVStream* stream = format->streams[index];
  closer.context = avcodec_alloc_context3(decoder);
  closer.frame = av_frame_alloc();
  closer.packet = av_packet_alloc();
  check(avcodec_parameters_to_context(closer.context, stream->codecpar), "video: decoder parameters");
  check(avcodec_open2(closer.context, decoder, nullptr), "video: cannot open the decoder");
  VideoFacts facts;
  facts.codec = decoder->name;
  facts.width = closer.context->width;
  facts.height = closer.context->height;
  facts.frames_per_second = av_q2d(stream->avg_frame_rate);
  if (format->duration > 0) facts.duration_s = static_cast<double>(format->duration) / AV_TIME_BASE;
  const auto drain = [&] {
    while (avcodec_receive_frame(closer.context, closer.frame) == 0) ++facts.frames;
  };
  while (av_read_frame(format, closer.packet) >= 0) {
    if (closer.packet->stream_index == index) {
      check(avcodec_send_packet(closer.context, closer.packet), "video: decoding failed");
      drain();
    }
    av_packet_unref(closer.packet);
  }
  avcodec_send_packet(closer.context, nullptr);
  drain();
  return facts;
}

}  // namespace stylet
