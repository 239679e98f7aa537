// Decoding one mask image and binarizing it to 1 bit per pixel. The file is never read
// whole up front: its header is read first (image_header.h), the declared size is
// checked against the pixel limit and against the file, then the image data is
// checked (png_check.h, the TGA RLE walk), and only then decoded. PNG, BMP and TGA
// decode with stb_image reading the file through callbacks; JPEG with libjpeg-turbo
// and PGM/PPM here, both row by row straight into the masks.
#include "input/mask_decode.h"

#include <jpeglib.h>
#include <jerror.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "input/exr_decode.h"
#include "input/image_bytes.h"
#include "input/image_header.h"
#include "input/row_binarize.h"
#include "input/tiff_decode.h"
#include "tutrace/error.h"

namespace tutrace::detail {
namespace {

// --- PNG, BMP, TGA: stb_image through callbacks ------------------------------------

// stb_image is C: nothing may throw through it, so a read error is kept for later.
struct StbStream {
  ByteReader reader;
  std::exception_ptr error;
};

int stbRead(void* user, char* data, int size) {
  auto* s = static_cast<StbStream*>(user);
  try {
    return static_cast<int>(s->reader.read(data, static_cast<std::size_t>(size)));
  } catch (...) {
    s->error = std::current_exception();
    return 0;
  }
}
void stbSkip(void* user, int n) { static_cast<StbStream*>(user)->reader.skip(n); }
int stbEof(void* user) {
  auto* s = static_cast<StbStream*>(user);
  return s->error || s->reader.atEnd();
}

DecodedFrame decodeWithStb(const ImageHeader& header, const ByteSource& source, ChannelMode mode, double threshold) {
  // Masks are never flipped, whatever another part of the program set globally.
  stbi_set_flip_vertically_on_load_thread(0);
  const stbi_io_callbacks callbacks{stbRead, stbSkip, stbEof};
  StbStream stream{ByteReader(source), nullptr};
  const bool is16 = header.bits == 16;
  int w = 0, h = 0, n = 0;
  struct Free { void operator()(void* p) const { stbi_image_free(p); } };
  std::unique_ptr<void, Free> pixels(is16 ? static_cast<void*>(stbi_load_16_from_callbacks(&callbacks, &stream, &w, &h, &n, 0))
                                          : static_cast<void*>(stbi_load_from_callbacks(&callbacks, &stream, &w, &h, &n, 0)));
  if (stream.error) std::rethrow_exception(stream.error);
  if (!pixels) source.fail(std::string("cannot decode image (") + stbi_failure_reason() + ")");
  if (w != header.width || h != header.height || n < 1 || n > 4)
    source.fail("inconsistent image header (" + std::to_string(w) + "x" + std::to_string(h) + ", " + std::to_string(n) +
                " channels)");
  DecodedFrame out;
  out.width = w;
  out.height = h;
  out.channels = n;
  out.bits = is16 ? 16 : 8;
  out.has_alpha = n == 2 || n == 4;
  const std::size_t row = static_cast<std::size_t>(w) * static_cast<std::size_t>(n);
  if (is16) {
    const auto* p = static_cast<const std::uint16_t*>(pixels.get());
    binarizeRows<std::uint16_t>(out, mode, threshold, 65535, [&](int y) { return p + row * static_cast<std::size_t>(y); });
  } else {
    const auto* p = static_cast<const unsigned char*>(pixels.get());
    binarizeRows<unsigned char>(out, mode, threshold, 255, [&](int y) { return p + row * static_cast<std::size_t>(y); });
  }
  return out;
}

// --- PGM / PPM -----------------------------------------------------------------------

// Binary PGM/PPM, thresholded against the file's own maxval (a maxval-1 mask is 0/1).
// A sample above maxval is corrupt data, not a brighter pixel.
DecodedFrame decodePnm(const ImageHeader& header, const ByteSource& source, ChannelMode mode, double threshold) {
  DecodedFrame out;
  out.width = header.width;
  out.height = header.height;
  out.channels = header.pnm_channels;
  out.bits = header.bits;
  const std::size_t samples = static_cast<std::size_t>(header.width) * static_cast<std::size_t>(header.pnm_channels);
  const std::size_t bytes = samples * static_cast<std::size_t>(header.bits / 8);
  std::vector<unsigned char> raw(bytes);
  std::vector<std::uint16_t> wide(header.bits == 16 ? samples : 0);
  ByteReader reader(source, header.data_offset);
  const int maxval = header.pnm_maxval;
  auto readRow = [&](int y) {
    if (reader.read(raw.data(), bytes) != bytes) source.fail("truncated PGM/PPM (row " + std::to_string(y) + " cut short)");
    int top = 0;
    if (header.bits == 16) {
      for (std::size_t i = 0; i < samples; ++i) {
        wide[i] = static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]);
        top = std::max<int>(top, wide[i]);
      }
    } else if (maxval < 255) {
      top = *std::max_element(raw.begin(), raw.end());
    }
    if (top > maxval)
      source.fail("corrupt PGM/PPM (a sample of " + std::to_string(top) + " in row " + std::to_string(y) + " is over maxval " +
                  std::to_string(maxval) + ")");
  };
  if (header.bits == 16)
    binarizeRows<std::uint16_t>(out, mode, threshold, maxval, [&](int y) { readRow(y); return wide.data(); });
  else
    binarizeRows<unsigned char>(out, mode, threshold, maxval, [&](int y) { readRow(y); return raw.data(); });
  return out;
}

// --- JPEG: libjpeg-turbo -------------------------------------------------------------

// JPEG goes through libjpeg-turbo, not stb_image: stb's JPEG decoder asserts (aborts the
// process) on some corrupt Huffman data (found by fuzz_mask_decode), and libjpeg-turbo
// is hardened against hostile files. Corrupt-data warnings are errors here: a mask
// with a patched-over gap would be traced as if it were right.
struct JpegErrorManager {
  jpeg_error_mgr base;  // first member: libjpeg hands back a pointer to it
  std::jmp_buf escape;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpegErrorExit(j_common_ptr info) {
  auto* manager = reinterpret_cast<JpegErrorManager*>(info->err);
  (*info->err->format_message)(info, manager->message);
  std::longjmp(manager->escape, 1);
}

void jpegEmitMessage(j_common_ptr info, int level) {
  if (level < 0) jpegErrorExit(info);  // a warning: corrupt or truncated data
}

// libjpeg reads the file through a ByteReader, a piece at a time. At the end of the
// file it gets a fake EOI after a "premature end" warning, which is an error here.
struct JpegSource {
  jpeg_source_mgr base;  // first member
  ByteReader* reader;
  volatile bool read_failed;  // read after a longjmp
  JOCTET buffer[16 * 1024];
};

boolean jpegFill(j_decompress_ptr info) {
  auto* src = reinterpret_cast<JpegSource*>(info->src);
  std::size_t n = 0;
  try {
    n = src->reader->read(src->buffer, sizeof src->buffer);
  } catch (...) {
    src->read_failed = true;
  }
  if (n == 0) {
    WARNMS(info, JWRN_JPEG_EOF);
    src->buffer[0] = 0xff;
    src->buffer[1] = JPEG_EOI;
    n = 2;
  }
  src->base.next_input_byte = src->buffer;
  src->base.bytes_in_buffer = n;
  return TRUE;
}

void jpegSkip(j_decompress_ptr info, long count) {
  auto* src = reinterpret_cast<JpegSource*>(info->src);
  while (count > static_cast<long>(src->base.bytes_in_buffer)) {
    count -= static_cast<long>(src->base.bytes_in_buffer);
    jpegFill(info);
  }
  if (count > 0) {
    src->base.next_input_byte += count;
    src->base.bytes_in_buffer -= static_cast<std::size_t>(count);
  }
}

void jpegNothing(j_decompress_ptr) {}

// Decodes to 8-bit gray (1 channel) or RGB (3), binarizing each scanline as it comes.
// Only trivially destructible locals live between setjmp and longjmp; `row` and `out`
// are the caller's, constructed before.
bool decodeJpegRows(ByteReader& reader, DecodedFrame& out, std::vector<unsigned char>& row, ChannelMode mode,
                    double threshold, std::string& error) {
  jpeg_decompress_struct info;
  JpegErrorManager manager;
  JpegSource source;
  info.err = jpeg_std_error(&manager.base);
  manager.base.error_exit = jpegErrorExit;
  manager.base.emit_message = jpegEmitMessage;
  manager.message[0] = '\0';
  source.reader = &reader;
  source.read_failed = false;
  if (setjmp(manager.escape)) {
    jpeg_destroy_decompress(&info);
    error = source.read_failed ? "read error" : manager.message;
    return false;
  }
  jpeg_create_decompress(&info);
  source.base.next_input_byte = nullptr;
  source.base.bytes_in_buffer = 0;
  source.base.init_source = jpegNothing;
  source.base.fill_input_buffer = jpegFill;
  source.base.skip_input_data = jpegSkip;
  source.base.resync_to_restart = jpeg_resync_to_restart;
  source.base.term_source = jpegNothing;
  info.src = &source.base;
  jpeg_read_header(&info, TRUE);
  if (static_cast<int>(info.image_width) != out.width || static_cast<int>(info.image_height) != out.height ||
      (info.num_components != 1 && info.num_components != 3) || info.jpeg_color_space == JCS_CMYK ||
      info.jpeg_color_space == JCS_YCCK) {
    jpeg_destroy_decompress(&info);
    error = "the frame header does not match the first one read";
    return false;
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  out.channels = static_cast<int>(info.output_components);
  row.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.channels));
  binarizeRows<unsigned char>(out, mode, threshold, 255, [&](int) {
    JSAMPROW rows[1] = {row.data()};
    jpeg_read_scanlines(&info, rows, 1);
    return row.data();
  });
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

DecodedFrame decodeJpeg(const ImageHeader& header, const ByteSource& source, ChannelMode mode, double threshold) {
  DecodedFrame out;
  out.width = header.width;
  out.height = header.height;
  out.bits = 8;
  ByteReader reader(source);
  std::vector<unsigned char> row;
  std::string error;
  if (!decodeJpegRows(reader, out, row, mode, threshold, error))
    source.fail("corrupt or truncated JPEG (libjpeg: " + error + ")");
  return out;
}

DecodedFrame decodeSource(const ByteSource& source, const DecodeOptions& options) {
  if (isExr(source)) return decodeExr(source, options);
  if (!options.channel_name.empty())
    source.fail("--channel " + options.channel_name + " names an OpenEXR channel, and this file is not OpenEXR (use auto, "
                "alpha, luma or any)");
  if (isTiff(source)) return decodeTiff(source, options);
  const ImageHeader header = readImageHeader(source);
  checkFrameSize(header.width, header.height, options.max_pixels, source);
  checkImageData(header, source);
  switch (header.format) {
    case ImageFormat::Jpeg: return decodeJpeg(header, source, options.mode, options.threshold);
    case ImageFormat::Pnm: return decodePnm(header, source, options.mode, options.threshold);
    default: return decodeWithStb(header, source, options.mode, options.threshold);
  }
}

DecodeOptions modeOptions(ChannelMode mode, double threshold, std::int64_t max_pixels) {
  DecodeOptions options;
  options.mode = mode;
  options.threshold = threshold;
  options.max_pixels = max_pixels;
  return options;
}

}  // namespace

DecodedFrame decodeFrame(const std::string& path, int frame, const DecodeOptions& options) {
  const ImageFile file(path, frame);
  return decodeSource(file.source(), options);
}

DecodedFrame decodeFrameFromMemory(const std::vector<unsigned char>& data, const std::string& path, int frame,
                                   const DecodeOptions& options) {
  const ByteSource source(data.data(), data.size(), path, frame);
  return decodeSource(source, options);
}

DecodedFrame decodeFrame(const std::string& path, int frame, ChannelMode mode, double threshold,
                         std::int64_t max_pixels) {
  return decodeFrame(path, frame, modeOptions(mode, threshold, max_pixels));
}

DecodedFrame decodeFrameFromMemory(const std::vector<unsigned char>& data, const std::string& path, int frame,
                                   ChannelMode mode, double threshold, std::int64_t max_pixels) {
  return decodeFrameFromMemory(data, path, frame, modeOptions(mode, threshold, max_pixels));
}

FrameSize readFrameSize(const std::string& path, int frame, int page) {
  const ImageFile file(path, frame);
  const ByteSource& source = file.source();
  if (isExr(source)) return readExrSize(source);
  if (isTiff(source)) return readTiffSize(source, page);
  const ImageHeader header = readImageHeader(source);
  return {header.width, header.height};
}

}  // namespace tutrace::detail
