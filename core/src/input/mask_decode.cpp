// Decoding one mask image with stb_image and binarizing it immediately to 1 bit per
// pixel. The file is read into memory once so the size check (stbi_info), the PNG
// CRC check and the decode all look at the same bytes.
#include "input/mask_decode.h"

#include <jpeglib.h>
#include <stb_image.h>

#include "support/simd.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <climits>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include "tutrace/error.h"

namespace tutrace::detail {
namespace {

[[noreturn]] void fail(const std::string& path, int frame, const std::string& problem) {
  throw Error(ErrorKind::BadInput, path + " (frame " + std::to_string(frame) + "): " + problem, path, frame);
}

std::vector<unsigned char> readWholeFile(const std::string& path, int frame) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(path, frame, "cannot open file: " + std::string(std::strerror(errno)));
  std::streamoff size = in.tellg();
  if (size < 0) fail(path, frame, "cannot read file");
  if (size == 0) fail(path, frame, "empty file (0 bytes)");
  if (size > INT_MAX) fail(path, frame, "file too large to decode (" + std::to_string(size) + " bytes)");
  std::vector<unsigned char> data(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(data.data()), size)) fail(path, frame, "read error");
  return data;
}

std::uint32_t readBE32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// stb_image skips PNG CRCs, so a bit flip in IDAT would silently decode to a wrong
// mask. Walk the chunks ourselves; also catches truncation stb might tolerate.
void checkPngChunks(const std::vector<unsigned char>& data, const std::string& path, int frame) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (data.size() < 8 || std::memcmp(data.data(), kSignature, 8) != 0) return;  // not a PNG: stb decides
  std::size_t pos = 8;
  while (pos + 8 <= data.size()) {
    std::uint32_t length = readBE32(&data[pos]);
    std::string type;
    for (int i = 0; i < 4; ++i) {
      unsigned char c = data[pos + 4 + static_cast<std::size_t>(i)];
      type += std::isalpha(c) ? static_cast<char>(c) : '?';
    }
    if (length > 0x7fffffffu) fail(path, frame, "corrupt PNG (bad length in chunk " + type + ")");
    if (pos + 12 + length > data.size())
      fail(path, frame, "truncated PNG (chunk " + type + " cut short: " + std::to_string(data.size()) + " bytes in file)");
    std::uint32_t stored = readBE32(&data[pos + 8 + length]);
    if (crc32(&data[pos + 4], length + 4) != stored) fail(path, frame, "corrupt PNG (bad CRC in chunk " + type + ")");
    if (type == "IEND") return;
    pos += 12 + length;
  }
  fail(path, frame, "truncated PNG (no IEND chunk; " + std::to_string(data.size()) + " bytes in file)");
}

// The header's size against the pixel limit, before anything is decoded.
void checkFrameSize(int width, int height, std::int64_t max_pixels, const std::string& path, int frame) {
  const std::int64_t pixels = std::int64_t{width} * height;
  if (pixels > max_pixels)
    fail(path, frame, "frame too large: " + std::to_string(width) + "x" + std::to_string(height) + " = " +
                          std::to_string(pixels) + " pixels, the limit is " + std::to_string(max_pixels) + " pixels");
  if (width <= 0 || height <= 0) fail(path, frame, "image has no pixels");
}

// Smallest integer value that passes `value >= threshold * scale`.
std::int64_t cutoff(double threshold, double scale) {
  return static_cast<std::int64_t>(std::ceil(threshold * scale - 1e-9));
}

// The per-pixel tests, on integer channel values.
struct Thresholds {
  int cut;       // channel value >= cut passes
  int luma_cut;  // Rec.709 weights x 10000: integer luma test (65535 x 10000 fits in an int)
};

// One image with N channels of type T. Mode and channel count are fixed per call so the
// inner loop is branch-light; each 64-pixel word is built in a register and stored once.
template <typename T, int N>
void binarizeImage(const T* pixels, DecodedFrame& out, ChannelMode mode, Thresholds t, int full) {
  constexpr bool kAlpha = N == 2 || N == 4;
  const int w = out.width, h = out.height;
  const bool want_alpha_mask = kAlpha && (mode == ChannelMode::Alpha || mode == ChannelMode::Auto);
  const bool want_color_mask = mode != ChannelMode::Alpha;
  const bool luma = mode == ChannelMode::Luma;
  out.color = BitMask(w, h);
  if (want_alpha_mask && mode == ChannelMode::Auto) out.alpha = BitMask(w, h);
  BitMask& alpha_target = mode == ChannelMode::Auto ? out.alpha : out.color;
  // Alpha mode on a file without alpha: the whole image is opaque, so all foreground.
  if (mode == ChannelMode::Alpha && !kAlpha) {
    for (int y = 0; y < h; ++y) out.color.setSpan(y, 0, w);
    return;
  }
  int min_alpha = full;
  for (int y = 0; y < h; ++y) {
    const T* p = pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * N;
    std::uint64_t* color_row = out.color.row(y);
    std::uint64_t* alpha_row = want_alpha_mask ? alpha_target.row(y) : nullptr;
    for (int x0 = 0; x0 < w; x0 += 64) {
      const int count = std::min(64, w - x0);
      std::uint64_t color_bits = 0, alpha_bits = 0;
      int i = 0;
#if TUTRACE_SSE2
      // 8-bit grey, the usual mask file: 16 pixels per compare (SSE2 is baseline on x86-64).
      if constexpr (N == 1 && sizeof(T) == 1) {
        if (t.cut >= 1 && t.cut <= 255) {
          const __m128i cut = _mm_set1_epi8(static_cast<char>(t.cut));
          for (; i + 16 <= count; i += 16, p += 16) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
            const __m128i passes = _mm_cmpeq_epi8(_mm_max_epu8(v, cut), v);  // unsigned v >= cut
            color_bits |= std::uint64_t{static_cast<std::uint16_t>(_mm_movemask_epi8(passes))} << i;
          }
        }
      }
#endif
      for (; i < count; ++i, p += N) {
        const int r = p[0], g = N >= 3 ? p[1] : p[0], b = N >= 3 ? p[2] : p[0];
        if constexpr (kAlpha) {
          const int a = p[N - 1];
          min_alpha = std::min(min_alpha, a);
          alpha_bits |= std::uint64_t{a >= t.cut} << i;
        }
        if (!want_color_mask) continue;  // alpha mode: only the alpha test counts
        const bool fg = luma ? 2126 * r + 7152 * g + 722 * b >= t.luma_cut : std::max({r, g, b}) >= t.cut;
        color_bits |= std::uint64_t{fg} << i;
      }
      if (want_color_mask) color_row[x0 >> 6] = color_bits;
      if (want_alpha_mask) alpha_row[x0 >> 6] = alpha_bits;
    }
  }
  out.alpha_non_opaque = kAlpha && min_alpha < full;
}

template <typename T>
void binarize(const T* pixels, DecodedFrame& out, ChannelMode mode, double threshold, int full) {
  // Thresholds outside [0, 1] clamp to "everything" / "nothing" without overflowing.
  const auto clampCut = [](std::int64_t c, std::int64_t top) { return static_cast<int>(std::clamp<std::int64_t>(c, 0, top + 1)); };
  const Thresholds t{clampCut(cutoff(threshold, full), full),
                     clampCut(cutoff(threshold, full * 10000.0), std::int64_t{full} * 10000)};
  switch (out.channels) {
    case 1: binarizeImage<T, 1>(pixels, out, mode, t, full); break;
    case 2: binarizeImage<T, 2>(pixels, out, mode, t, full); break;
    case 3: binarizeImage<T, 3>(pixels, out, mode, t, full); break;
    default: binarizeImage<T, 4>(pixels, out, mode, t, full); break;
  }
}

// JPEG goes through libjpeg-turbo, not stb_image: stb's JPEG decoder asserts (aborts the
// process) on some corrupt Huffman data (found by fuzz_mask_decode), and libjpeg-turbo
// is hardened against hostile files. Corrupt-data warnings are errors here: a mask
// with a patched-over gap would be traced as if it were right.
//
// What stb_image would take for a JPEG (it is tried first): 0xff, any 0xff fill bytes,
// then the SOI code 0xd8. All of it goes to libjpeg, so stb never parses JPEG data.
bool isJpeg(const std::vector<unsigned char>& data) {
  if (data.empty() || data[0] != 0xff) return false;
  std::size_t i = 1;
  while (i < data.size() && data[i] == 0xff) ++i;
  return i < data.size() && data[i] == 0xd8;
}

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

// Decodes to 8-bit gray (1 channel) or RGB (3). Only trivially destructible locals live
// between setjmp and longjmp; `pixels` is the caller's, constructed before.
bool decodeJpeg(const std::vector<unsigned char>& data, std::int64_t max_pixels, std::vector<unsigned char>& pixels,
                int& width, int& height, int& channels, std::string& error) {
  jpeg_decompress_struct info;
  JpegErrorManager manager;
  info.err = jpeg_std_error(&manager.base);
  manager.base.error_exit = jpegErrorExit;
  manager.base.emit_message = jpegEmitMessage;
  manager.message[0] = '\0';
  if (setjmp(manager.escape)) {
    jpeg_destroy_decompress(&info);
    error = manager.message;
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, data.data(), static_cast<unsigned long>(data.size()));
  jpeg_read_header(&info, TRUE);
  width = static_cast<int>(info.image_width);
  height = static_cast<int>(info.image_height);
  if (std::int64_t{width} * height > max_pixels || width <= 0 || height <= 0) {
    jpeg_destroy_decompress(&info);
    channels = 0;  // the caller's checkFrameSize reports it
    return true;
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  channels = static_cast<int>(info.output_components);
  pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels));
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = pixels.data() + static_cast<std::size_t>(info.output_scanline) * static_cast<std::size_t>(width) *
                                       static_cast<std::size_t>(channels);
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

}  // namespace

std::uint32_t crc32(const unsigned char* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xffu] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

DecodedFrame decodeFrame(const std::string& path, int frame, ChannelMode mode, double threshold,
                         std::int64_t max_pixels) {
  return decodeFrameFromMemory(readWholeFile(path, frame), path, frame, mode, threshold, max_pixels);
}

DecodedFrame decodeFrameFromMemory(std::vector<unsigned char> data, const std::string& path, int frame,
                                   ChannelMode mode, double threshold, std::int64_t max_pixels) {
  if (data.empty()) fail(path, frame, "empty file (0 bytes)");
  if (data.size() > INT_MAX) fail(path, frame, "file too large to decode (" + std::to_string(data.size()) + " bytes)");
  checkPngChunks(data, path, frame);
  if (isJpeg(data)) {
    DecodedFrame out;
    std::vector<unsigned char> pixels;
    std::string error;
    if (!decodeJpeg(data, max_pixels, pixels, out.width, out.height, out.channels, error))
      fail(path, frame, "corrupt or truncated JPEG (libjpeg: " + error + ")");
    checkFrameSize(out.width, out.height, max_pixels, path, frame);
    data.clear();
    data.shrink_to_fit();
    out.bits = 8;
    out.has_alpha = false;
    binarize(pixels.data(), out, mode, threshold, 255);
    return out;
  }
  const int len = static_cast<int>(data.size());
  // Masks are never flipped, whatever another part of the program set globally.
  stbi_set_flip_vertically_on_load_thread(0);
  DecodedFrame out;
  int comp = 0;
  if (!stbi_info_from_memory(data.data(), len, &out.width, &out.height, &comp))
    fail(path, frame, std::string("not a readable image (") + stbi_failure_reason() + ")");
  checkFrameSize(out.width, out.height, max_pixels, path, frame);
  const bool is16 = stbi_is_16_bit_from_memory(data.data(), len) != 0;
  int w = 0, h = 0, n = 0;
  struct Free { void operator()(void* p) const { stbi_image_free(p); } };
  std::unique_ptr<void, Free> pixels_buf(is16 ? static_cast<void*>(stbi_load_16_from_memory(data.data(), len, &w, &h, &n, 0))
                                              : static_cast<void*>(stbi_load_from_memory(data.data(), len, &w, &h, &n, 0)));
  if (!pixels_buf) fail(path, frame, std::string("cannot decode image (") + stbi_failure_reason() + ")");
  data.clear();
  data.shrink_to_fit();
  if (w != out.width || h != out.height || n < 1 || n > 4)
    fail(path, frame, "inconsistent image header (" + std::to_string(w) + "x" + std::to_string(h) + ", " +
                          std::to_string(n) + " channels)");
  out.channels = n;
  out.bits = is16 ? 16 : 8;
  out.has_alpha = n == 2 || n == 4;
  if (is16)
    binarize(static_cast<const std::uint16_t*>(pixels_buf.get()), out, mode, threshold, 65535);
  else
    binarize(static_cast<const unsigned char*>(pixels_buf.get()), out, mode, threshold, 255);
  return out;
}

}  // namespace tutrace::detail
