#include "matte_writers.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfTiledOutputFile.h>
#include <half.h>
#include <tiffio.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/pixdesc.h>
}

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>

namespace tutrace::testing {

bool writeExr(const std::string& path, const ExrSpec& spec, std::string* error) {
  try {
    const int dw = spec.data_width > 0 ? spec.data_width : spec.width;
    const int dh = spec.data_height > 0 ? spec.data_height : spec.height;
    const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(spec.width - 1, spec.height - 1));
    const Imath::Box2i data(Imath::V2i(spec.data_x0, spec.data_y0),
                            Imath::V2i(spec.data_x0 + dw - 1, spec.data_y0 + dh - 1));
    const Imf::Compression compression = spec.compression >= 0 ? static_cast<Imf::Compression>(spec.compression)
                                         : spec.piz                ? Imf::PIZ_COMPRESSION
                                         : spec.zip                ? Imf::ZIP_COMPRESSION
                                                                   : Imf::NO_COMPRESSION;
    Imf::Header header(display, data, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y, compression);
    const auto typeOf = [&spec](const ExrChannelData& c) {
      return c.type >= 0 ? static_cast<Imf::PixelType>(c.type) : spec.half ? Imf::HALF : Imf::FLOAT;
    };
    for (const ExrChannelData& c : spec.channels) header.channels().insert(c.name, Imf::Channel(typeOf(c)));
    std::vector<std::vector<half>> halves;
    std::vector<std::vector<unsigned>> uints;
    Imf::FrameBuffer buffer;
    for (const ExrChannelData& c : spec.channels) {
      if (typeOf(c) == Imf::HALF) {
        halves.emplace_back(c.values.begin(), c.values.end());
        buffer.insert(c.name, Imf::Slice::Make(Imf::HALF, halves.back().data(), data, sizeof(half), sizeof(half) * dw));
      } else if (typeOf(c) == Imf::UINT) {
        uints.emplace_back();
        for (const float v : c.values) uints.back().push_back(v >= 0.0f && v < 4e9f ? static_cast<unsigned>(v) : 7u);
        buffer.insert(c.name, Imf::Slice::Make(Imf::UINT, uints.back().data(), data, sizeof(unsigned), sizeof(unsigned) * dw));
      } else {
        buffer.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.values.data(), data, sizeof(float), sizeof(float) * dw));
      }
    }
    if (spec.tiled) {
      header.setTileDescription(Imf::TileDescription(spec.tile_width, spec.tile_height, Imf::ONE_LEVEL));
      Imf::TiledOutputFile file(path.c_str(), header);
      file.setFrameBuffer(buffer);
      file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
    } else {
      Imf::OutputFile file(path.c_str(), header);
      file.setFrameBuffer(buffer);
      file.writePixels(dh);
    }
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

bool writeTiff(const std::string& path, const std::vector<TiffPage>& pages) {
  TIFF* tiff = TIFFOpen(path.c_str(), "w");
  if (!tiff) return false;
  bool ok = true;
  for (const TiffPage& page : pages) {
    TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(page.width));
    TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(page.height));
    TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, static_cast<std::uint16_t>(page.channels));
    TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, static_cast<std::uint16_t>(page.bits));
    TIFFSetField(tiff, TIFFTAG_SAMPLEFORMAT, static_cast<std::uint16_t>(page.bits == 32 ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT));
    TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, static_cast<std::uint16_t>(page.channels >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK));
    TIFFSetField(tiff, TIFFTAG_PLANARCONFIG,
                 static_cast<std::uint16_t>(page.planar ? PLANARCONFIG_SEPARATE : PLANARCONFIG_CONTIG));
    TIFFSetField(tiff, TIFFTAG_COMPRESSION, static_cast<std::uint16_t>(COMPRESSION_ADOBE_DEFLATE));
    constexpr int kTile = 16, kStripRows = 8;
    if (page.tiled) {
      TIFFSetField(tiff, TIFFTAG_TILEWIDTH, static_cast<std::uint32_t>(kTile));
      TIFFSetField(tiff, TIFFTAG_TILELENGTH, static_cast<std::uint32_t>(kTile));
    } else {
      TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, static_cast<std::uint32_t>(kStripRows));
    }
    if (page.channels == 2 || page.channels == 4) {
      const std::uint16_t extra[1] = {EXTRASAMPLE_UNASSALPHA};
      TIFFSetField(tiff, TIFFTAG_EXTRASAMPLES, static_cast<std::uint16_t>(1), extra);
    }
    if (pages.size() > 1) TIFFSetField(tiff, TIFFTAG_SUBFILETYPE, static_cast<std::uint32_t>(FILETYPE_PAGE));
    const int planes = page.planar ? page.channels : 1, per_pixel = page.planar ? 1 : page.channels;
    const int bytes = page.bits / 8, block_width = page.tiled ? kTile : page.width;
    const int block_rows = page.tiled ? kTile : kStripRows;
    // Tiles and strips alike: blocks of block_width x block_rows pixels, tiles padded with 0.
    std::vector<unsigned char> block;
    for (int p = 0; p < planes && ok; ++p)
      for (int y0 = 0; y0 < page.height && ok; y0 += block_rows)
        for (int x0 = 0; x0 < page.width && ok; x0 += block_width) {
          const int rows = page.tiled ? block_rows : std::min(block_rows, page.height - y0);
          block.assign(static_cast<std::size_t>(block_width * rows * per_pixel * bytes), 0);
          for (int r = 0; r < rows && y0 + r < page.height; ++r)
            for (int x = 0; x < block_width && x0 + x < page.width; ++x)
              for (int c = 0; c < per_pixel; ++c) {
                const std::size_t from = (static_cast<std::size_t>(y0 + r) * static_cast<std::size_t>(page.width) +
                                          static_cast<std::size_t>(x0 + x)) * static_cast<std::size_t>(page.channels) +
                                         static_cast<std::size_t>(p + c);
                const double v = page.samples[from];
                unsigned char* to = block.data() + static_cast<std::size_t>(((r * block_width + x) * per_pixel + c) * bytes);
                // Only the sample's own type: a 16-bit value does not fit the 8-bit one.
                if (bytes == 1) {
                  const auto u8 = static_cast<unsigned char>(v);
                  std::memcpy(to, &u8, 1);
                } else if (bytes == 2) {
                  const auto u16 = static_cast<std::uint16_t>(v);
                  std::memcpy(to, &u16, 2);
                } else {
                  const auto f = static_cast<float>(v);
                  std::memcpy(to, &f, 4);
                }
              }
          const auto plane = static_cast<std::uint16_t>(p);
          ok = page.tiled ? TIFFWriteTile(tiff, block.data(), static_cast<std::uint32_t>(x0), static_cast<std::uint32_t>(y0), 0, plane) >= 0
                          : TIFFWriteEncodedStrip(tiff, TIFFComputeStrip(tiff, static_cast<std::uint32_t>(y0), plane),
                                                  block.data(), static_cast<tmsize_t>(block.size())) >= 0;
        }
    ok = ok && TIFFWriteDirectory(tiff);
  }
  TIFFClose(tiff);
  return ok;
}

namespace {

std::string avText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// Fills `frame` (of a format with plain samples) from `source`: the Y or R, G, B
// components from luma, chroma at mid-scale, alpha from alpha.
void fillFrame(AVFrame* frame, const VideoFrame& source) {
  const AVPixFmtDescriptor* desc = av_pix_fmt_desc_get(static_cast<AVPixelFormat>(frame->format));
  const bool rgb = desc->flags & AV_PIX_FMT_FLAG_RGB;
  const bool alpha = desc->flags & AV_PIX_FMT_FLAG_ALPHA;
  const int w = frame->width, h = frame->height;
  std::vector<std::uint16_t> line(static_cast<std::size_t>(w));
  for (int c = 0; c < desc->nb_components; ++c) {
    const bool chroma = !rgb && (c == 1 || c == 2);
    const bool is_alpha = alpha && c == desc->nb_components - 1;
    const int cw = chroma ? AV_CEIL_RSHIFT(w, desc->log2_chroma_w) : w;
    const int ch = chroma ? AV_CEIL_RSHIFT(h, desc->log2_chroma_h) : h;
    for (int y = 0; y < ch; ++y) {
      for (int x = 0; x < cw; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        line[static_cast<std::size_t>(x)] = chroma     ? 128
                                            : is_alpha ? (source.alpha.empty() ? 255 : source.alpha[i])
                                                       : source.luma[i];
      }
      av_write_image_line2(line.data(), frame->data, frame->linesize, desc, 0, y, c, cw, 2);
    }
  }
}

}  // namespace

bool writeVideo(const std::string& path, const std::string& codec_name, const std::string& pixel_format, int width,
                int height, int rate_numerator, int rate_denominator, const std::vector<VideoFrame>& frames,
                std::string* error) {
  const auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const AVCodec* codec = avcodec_find_encoder_by_name(codec_name.c_str());
  if (!codec) return fail("no encoder " + codec_name);
  const AVPixelFormat format = av_get_pix_fmt(pixel_format.c_str());
  AVFormatContext* out = nullptr;
  if (avformat_alloc_output_context2(&out, nullptr, nullptr, path.c_str()) < 0 || !out) return fail("no muxer for " + path);
  struct Close {
    AVFormatContext* out;
    AVCodecContext* codec = nullptr;
    ~Close() {
      avcodec_free_context(&codec);
      if (out->pb) avio_closep(&out->pb);
      avformat_free_context(out);
    }
  } close{out};
  AVStream* stream = avformat_new_stream(out, nullptr);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  close.codec = ctx;
  ctx->width = width;
  ctx->height = height;
  ctx->pix_fmt = format;
  ctx->time_base = AVRational{rate_denominator, rate_numerator};
  ctx->framerate = AVRational{rate_numerator, rate_denominator};
  ctx->gop_size = 1;
  if (out->oformat->flags & AVFMT_GLOBALHEADER) ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  int err = avcodec_open2(ctx, codec, nullptr);
  if (err < 0) return fail("cannot open " + codec_name + ": " + avText(err));
  avcodec_parameters_from_context(stream->codecpar, ctx);
  stream->time_base = ctx->time_base;
  stream->avg_frame_rate = ctx->framerate;
  if ((err = avio_open(&out->pb, path.c_str(), AVIO_FLAG_WRITE)) < 0) return fail("cannot write " + path + ": " + avText(err));
  if ((err = avformat_write_header(out, nullptr)) < 0) return fail("header: " + avText(err));
  std::unique_ptr<AVPacket, void (*)(AVPacket*)> packet(av_packet_alloc(), [](AVPacket* p) { av_packet_free(&p); });
  const auto drain = [&]() {
    while (avcodec_receive_packet(ctx, packet.get()) == 0) {
      av_packet_rescale_ts(packet.get(), ctx->time_base, stream->time_base);
      packet->stream_index = stream->index;
      av_interleaved_write_frame(out, packet.get());
    }
  };
  for (std::size_t k = 0; k < frames.size(); ++k) {
    // A fresh frame each time: an encoder may keep a reference to the last one.
    std::unique_ptr<AVFrame, void (*)(AVFrame*)> frame(av_frame_alloc(), [](AVFrame* f) { av_frame_free(&f); });
    frame->format = format;
    frame->width = width;
    frame->height = height;
    if (av_frame_get_buffer(frame.get(), 0) < 0) return fail("no frame buffer");
    // av_write_image_line2 ORs samples into the buffer.
    for (AVBufferRef* buffer : frame->buf)
      if (buffer) std::memset(buffer->data, 0, buffer->size);
    fillFrame(frame.get(), frames[k]);
    frame->pts = static_cast<std::int64_t>(k);
    if ((err = avcodec_send_frame(ctx, frame.get())) < 0) return fail("encode: " + avText(err));
    drain();
  }
  avcodec_send_frame(ctx, nullptr);
  drain();
  if ((err = av_write_trailer(out)) < 0) return fail("trailer: " + avText(err));
  return true;
}

}  // namespace tutrace::testing
