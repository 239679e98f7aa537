#include "input/video_decode.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <mutex>
#include <string>
#include <vector>

#include "input/image_header.h"
#include "input/row_binarize.h"
#include "input/video_library.h"
#include "tutrace/error.h"

namespace tutrace::detail {
namespace {

// FFmpeg's functions, opened by the first VideoFile (which names its file when they
// cannot be).
const VideoLibrary& av() {
  static const std::string unnamed;
  return videoLibrary(unnamed);
}

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av().av_strerror(code, text, sizeof text);
  return text;
}

// FFmpeg's log is process-wide; a library must not print into its caller's terminal.
void quietLog() {
  static std::once_flag once;
  std::call_once(once, [] { av().av_log_set_level(AV_LOG_QUIET); });
}

// libavformat is C: nothing may throw through it, so a read error is kept for later.
struct AvStream {
  const ByteSource* source = nullptr;
  std::int64_t position = 0;
  std::exception_ptr read_error;
};

int avRead(void* opaque, std::uint8_t* data, int size) {
  auto* s = static_cast<AvStream*>(opaque);
  try {
    const std::size_t n = s->source->read(s->position, data, static_cast<std::size_t>(size));
    if (n == 0) return AVERROR_EOF;
    s->position += static_cast<std::int64_t>(n);
    return static_cast<int>(n);
  } catch (...) {
    s->read_error = std::current_exception();
    return AVERROR(EIO);
  }
}

std::int64_t avSeek(void* opaque, std::int64_t offset, int whence) {
  auto* s = static_cast<AvStream*>(opaque);
  if (whence & AVSEEK_SIZE) return s->source->size();
  whence &= ~AVSEEK_FORCE;
  const std::int64_t base = whence == SEEK_CUR ? s->position : whence == SEEK_END ? s->source->size() : 0;
  if (offset > INT64_MAX / 2 || offset < -INT64_MAX / 2 || base + offset < 0) return AVERROR(EINVAL);
  s->position = base + offset;
  return s->position;
}

struct FreeIo {
  void operator()(AVIOContext* io) const {
    av().av_freep(&io->buffer);
    av().avio_context_free(&io);
  }
};
struct CloseFormat { void operator()(AVFormatContext* f) const { av().avformat_close_input(&f); } };
struct FreeCodec { void operator()(AVCodecContext* c) const { av().avcodec_free_context(&c); } };

// An opened container with its first video stream's decoder. Every resource is held by
// a member, so a constructor that throws frees what it opened.
class VideoFile {
 public:
  explicit VideoFile(const ByteSource& source) {
    videoLibrary(source.path());
    quietLog();
    stream_.source = &source;
    constexpr int kBufferBytes = 64 * 1024;
    auto* buffer = static_cast<unsigned char*>(av().av_malloc(kBufferBytes));
    if (!buffer) throw std::bad_alloc();
    io_.reset(av().avio_alloc_context(buffer, kBufferBytes, 0, &stream_, avRead, nullptr, avSeek));
    if (!io_) {
      av().av_free(buffer);
      throw std::bad_alloc();
    }
    AVFormatContext* format = av().avformat_alloc_context();
    if (!format) throw std::bad_alloc();
    format->pb = io_.get();
    format->flags |= AVFMT_FLAG_CUSTOM_IO;
    format->max_streams = 64;
    // On failure avformat_open_input frees the context itself.
    int err = av().avformat_open_input(&format, source.path().c_str(), nullptr, nullptr);
    // Matroska without a single frame ends inside what the demuxer reads to open it.
    if (err == AVERROR_EOF) fail("not a readable video (it ends before its first frame)");
    if (err < 0) fail("not a readable video (" + avError(err) + ")");
    format_.reset(format);
    // The decoders opened to find the streams' parameters refuse huge frames too (the
    // caller checks the stream's size against its own limit).
    std::vector<AVDictionary*> stream_options(format_->nb_streams, nullptr);
    for (AVDictionary*& d : stream_options) av().av_dict_set_int(&d, "max_pixels", SequenceParams{}.max_frame_pixels, 0);
    err = av().avformat_find_stream_info(format_.get(), stream_options.empty() ? nullptr : stream_options.data());
    for (AVDictionary*& d : stream_options) av().av_dict_free(&d);
    if (err < 0) fail("corrupt video (" + avError(err) + ")");
    index_ = av().av_find_best_stream(format_.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index_ < 0) fail("no video stream");
  }

  [[noreturn]] void fail(const std::string& problem) const {
    if (stream_.read_error) std::rethrow_exception(stream_.read_error);
    stream_.source->fail(problem);
  }
  AVFormatContext* format() const { return format_.get(); }
  AVStream* stream() const { return format_->streams[index_]; }
  int index() const { return index_; }

  AVCodecContext* openDecoder(std::int64_t max_pixels) {
    const AVCodec* decoder = av().avcodec_find_decoder(stream()->codecpar->codec_id);
    if (!decoder) fail(std::string("no decoder for the video's codec ") + av().avcodec_get_name(stream()->codecpar->codec_id));
    codec_.reset(av().avcodec_alloc_context3(decoder));
    if (!codec_ || av().avcodec_parameters_to_context(codec_.get(), stream()->codecpar) < 0) throw std::bad_alloc();
    codec_->max_pixels = max_pixels;
    codec_->thread_count = 1;  // frames of one file come in order; the caller decodes files in parallel
    codec_->err_recognition = AV_EF_EXPLODE | AV_EF_CRCCHECK;  // corrupt data is an error, not concealed
    const int err = av().avcodec_open2(codec_.get(), decoder, nullptr);
    if (err < 0) fail("cannot open the video decoder (" + avError(err) + ")");
    return codec_.get();
  }

 private:
  AvStream stream_;
  std::unique_ptr<AVIOContext, FreeIo> io_;  // declared first: freed last
  std::unique_ptr<AVFormatContext, CloseFormat> format_;
  std::unique_ptr<AVCodecContext, FreeCodec> codec_;
  int index_ = -1;
};

struct FreePacket { void operator()(AVPacket* p) const { av().av_packet_free(&p); } };
struct FreeFrame { void operator()(AVFrame* f) const { av().av_frame_free(&f); } };
struct FreeSws { void operator()(SwsContext* c) const { av().sws_freeContext(c); } };

// Reads one frame's samples row by row, as N channels of 16 bits: exact for the
// formats with plain samples, through libswscale (to RGBA64) for the others.
class FrameSamples {
 public:
  FrameSamples(const AVFrame* frame, ChannelMode mode) : frame_(frame) {
    const auto format = static_cast<AVPixelFormat>(frame->format);
    const AVPixFmtDescriptor* desc = av().av_pix_fmt_desc_get(format);
    has_alpha_ = desc && (desc->flags & AV_PIX_FMT_FLAG_ALPHA);
    const bool plain = desc && !(desc->flags & (AV_PIX_FMT_FLAG_PAL | AV_PIX_FMT_FLAG_BITSTREAM | AV_PIX_FMT_FLAG_HWACCEL |
                                                AV_PIX_FMT_FLAG_BAYER | AV_PIX_FMT_FLAG_FLOAT)) &&
                       desc->comp[0].depth <= 16;
    const bool rgb = desc && (desc->flags & AV_PIX_FMT_FLAG_RGB);
    if (mode == ChannelMode::Auto) mode = has_alpha_ ? ChannelMode::Alpha : ChannelMode::Luma;
    mode_ = mode;
    const bool colour = mode == ChannelMode::Any || (mode == ChannelMode::Luma && rgb);
    if (!plain || (colour && !rgb)) convert();
    desc_ = av().av_pix_fmt_desc_get(static_cast<AVPixelFormat>(source_->format));
    full_ = (1 << desc_->comp[0].depth) - 1;
    if (mode == ChannelMode::Alpha) {
      components_ = {has_alpha_ ? desc_->nb_components - 1 : 0};
    } else if (colour) {
      components_ = {0, 1, 2};
    } else {
      components_ = {0};  // Y, or grey
      limited_ = !(desc_->flags & AV_PIX_FMT_FLAG_RGB) && frame->color_range == AVCOL_RANGE_MPEG && desc_->nb_components >= 3;
    }
    row_.resize(static_cast<std::size_t>(frame->width) * components_.size());
    line_.resize(static_cast<std::size_t>(frame->width));
  }

  int channels() const { return static_cast<int>(components_.size()); }
  int full() const { return full_; }
  int bits() const { return desc_->comp[0].depth; }
  bool hasAlpha() const { return has_alpha_; }
  // The mode binarizing the samples: the alpha channel alone is tested as a value.
  ChannelMode mode() const { return mode_ == ChannelMode::Alpha && has_alpha_ ? ChannelMode::Any : mode_; }
  ChannelMode chosen() const { return mode_; }

  const std::uint16_t* row(int y) {
    const int n = channels();
    for (int c = 0; c < n; ++c) {
      av().av_read_image_line2(line_.data(), const_cast<const std::uint8_t**>(source_->data), source_->linesize, desc_, 0, y,
                          components_[static_cast<std::size_t>(c)], source_->width, 0, 2);
      for (std::size_t x = 0; x < line_.size(); ++x) {
        int v = line_[x];
        if (limited_) {
          // Y' from [16, 235] (scaled to the depth) to full range.
          const int shift = desc_->comp[0].depth - 8;
          v = std::clamp((v - (16 << shift)) * full_ / (219 << shift), 0, full_);
        }
        row_[x * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(v);
      }
    }
    return row_.data();
  }

 private:
  void convert() {
    converted_.reset(av().av_frame_alloc());
    if (!converted_) throw std::bad_alloc();
    converted_->format = AV_PIX_FMT_RGBA64;
    converted_->width = frame_->width;
    converted_->height = frame_->height;
    if (av().av_frame_get_buffer(converted_.get(), 0) < 0) throw std::bad_alloc();
    sws_.reset(av().sws_getContext(frame_->width, frame_->height, static_cast<AVPixelFormat>(frame_->format), frame_->width,
                              frame_->height, AV_PIX_FMT_RGBA64, SWS_POINT | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr,
                              nullptr, nullptr));
    if (!sws_) throw std::runtime_error("no conversion from the pixel format");
    av().sws_scale(sws_.get(), frame_->data, frame_->linesize, 0, frame_->height, converted_->data, converted_->linesize);
    source_ = converted_.get();
  }

  const AVFrame* frame_;
  const AVFrame* source_ = frame_;
  std::unique_ptr<AVFrame, FreeFrame> converted_;
  std::unique_ptr<SwsContext, FreeSws> sws_;
  const AVPixFmtDescriptor* desc_ = nullptr;
  ChannelMode mode_ = ChannelMode::Auto;
  std::vector<int> components_;
  std::vector<std::uint16_t> row_;
  std::vector<std::uint16_t> line_;
  int full_ = 255;
  bool has_alpha_ = false;
  bool limited_ = false;
};

DecodedFrame binarizeFrame(const AVFrame* frame, const DecodeOptions& options) {
  FrameSamples samples(frame, options.mode);
  DecodedFrame out;
  out.width = frame->width;
  out.height = frame->height;
  out.channels = samples.channels();
  out.bits = samples.bits() > 8 ? 16 : 8;
  out.has_alpha = samples.hasAlpha();
  if (options.mode == ChannelMode::Auto) out.test = samples.hasAlpha() ? "the video's alpha" : "the video's luma";
  binarizeRows<std::uint16_t>(out, samples.mode(), options.threshold, samples.full(), [&](int y) { return samples.row(y); });
  if (options.mode == ChannelMode::Auto) out.has_alpha = false;  // decided here, not by the sequence
  return out;
}

}  // namespace

bool isVideoPath(const std::string& path) {
  static const char* const kExtensions[] = {".mov", ".mp4", ".m4v", ".mkv", ".webm", ".avi", ".mxf", ".nut"};
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

VideoInfo probeVideo(const ByteSource& source, int limit) {
  VideoFile file(source);
  VideoInfo info;
  const AVStream* stream = file.stream();
  const AVRational rate = stream->avg_frame_rate.num > 0 ? stream->avg_frame_rate : stream->r_frame_rate;
  if (rate.num > 0 && rate.den > 0) info.rate_numerator = rate.num, info.rate_denominator = rate.den;
  info.width = stream->codecpar->width;
  info.height = stream->codecpar->height;
  std::unique_ptr<AVPacket, FreePacket> packet(av().av_packet_alloc());
  if (!packet) throw std::bad_alloc();
  int err = 0;
  while ((err = av().av_read_frame(file.format(), packet.get())) >= 0) {
    if (packet->stream_index == file.index() && ++info.frames > limit)
      source.fail("the video has more than " + std::to_string(limit) + " frames, the limit of frames per sequence");
    av().av_packet_unref(packet.get());
  }
  if (err != AVERROR_EOF) file.fail("corrupt video (" + avError(err) + " after " + std::to_string(info.frames) + " frames)");
  if (info.frames == 0) source.fail("the video has no frames");
  // A cut-short file ends early without a demuxer error: its header still says how long
  // it was.
  const AVFormatContext* format = file.format();
  long long declared = stream->nb_frames;
  double seconds = 0.0;
  if (stream->duration != AV_NOPTS_VALUE && stream->duration > 0)
    seconds = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
  else if (format->nb_streams == 1 && format->duration > 0)
    seconds = static_cast<double>(format->duration) / AV_TIME_BASE;
  if (declared <= 0 && seconds > 0.0 && info.rate_numerator > 0)
    declared = std::llround(seconds * static_cast<double>(info.rate_numerator) / static_cast<double>(info.rate_denominator));
  if (declared > info.frames)
    source.fail("truncated video: the header declares " + std::to_string(declared) + " frames, the file holds " +
                std::to_string(info.frames));
  return info;
}

std::vector<DecodedFrame> decodeVideo(const ByteSource& source, const DecodeOptions& options, int first, int last,
                                      const Progress& progress) {
  VideoFile file(source);
  const AVCodecParameters* par = file.stream()->codecpar;
  if (par->width > 0 && par->height > 0) checkFrameSize(par->width, par->height, options.max_pixels, source);
  AVCodecContext* codec = file.openDecoder(options.max_pixels);
  std::unique_ptr<AVPacket, FreePacket> packet(av().av_packet_alloc());
  std::unique_ptr<AVFrame, FreeFrame> frame(av().av_frame_alloc());
  if (!packet || !frame) throw std::bad_alloc();
  std::vector<DecodedFrame> frames;
  int next = 0;  // number of the next decoded frame
  const auto failAt = [&](int k, const std::string& problem) { failFrame(source.path(), k, problem); };
  // Takes every frame the decoder has ready; false once the last wanted one is in.
  const auto receive = [&]() {
    for (;;) {
      const int err = av().avcodec_receive_frame(codec, frame.get());
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return true;
      if (err < 0) failAt(next, "corrupt video frame (" + avError(err) + ")");
      if (frame->decode_error_flags || (frame->flags & AV_FRAME_FLAG_CORRUPT)) failAt(next, "corrupt video frame");
      if (frame->width != par->width || frame->height != par->height)
        failAt(next, "frame of " + std::to_string(frame->width) + "x" + std::to_string(frame->height) +
                         " in a video of " + std::to_string(par->width) + "x" + std::to_string(par->height));
      if (progress.cancelled()) throw Cancelled{};
      if (next >= first) {
        try {
          frames.push_back(binarizeFrame(frame.get(), options));
        } catch (const std::exception& e) {
          failAt(next, std::string("cannot read the frame's pixels (") + e.what() + ")");
        }
        progress.report(static_cast<double>(next - first + 1) / static_cast<double>(last - first + 1));
      }
      av().av_frame_unref(frame.get());
      if (++next > last) return false;
    }
  };
  int err = 0;
  bool more = true;
  while (more && (err = av().av_read_frame(file.format(), packet.get())) >= 0) {
    if (packet->stream_index == file.index()) {
      const int sent = av().avcodec_send_packet(codec, packet.get());
      if (sent < 0 && sent != AVERROR(EAGAIN)) failAt(next, "corrupt video frame (" + avError(sent) + ")");
      more = receive();
    }
    av().av_packet_unref(packet.get());
  }
  if (more && err != AVERROR_EOF) file.fail("corrupt video (" + avError(err) + " after frame " + std::to_string(next) + ")");
  if (more) {
    av().avcodec_send_packet(codec, nullptr);  // drain the frames the decoder still holds
    receive();
  }
  if (next <= last)
    source.fail("the video ends after " + std::to_string(next) + " frames; frame " + std::to_string(last) +
                " was expected (the container lists more)");
  return frames;
}

}  // namespace tutrace::detail
