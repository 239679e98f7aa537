// Decoding one mask image with stb_image and binarizing it immediately to 1 bit per
// pixel. The file is read into memory once so the size check (stbi_info), the PNG
// CRC check and the decode all look at the same bytes.
#include "mask_decode.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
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

// Smallest integer value that passes `value >= threshold * scale`.
std::int64_t cutoff(double threshold, double scale) {
  return static_cast<std::int64_t>(std::ceil(threshold * scale - 1e-9));
}

template <typename T>
void binarize(const T* pixels, DecodedFrame& out, ChannelMode mode, double threshold, std::int64_t full) {
  const int w = out.width, h = out.height, n = out.channels;
  const bool alpha = out.has_alpha;
  const std::int64_t cut = cutoff(threshold, static_cast<double>(full));
  // Rec.709 weights scaled by 10000 keep the luma test in integers.
  const std::int64_t luma_cut = cutoff(threshold, static_cast<double>(full) * 10000.0);
  const bool want_alpha_mask = (mode == ChannelMode::Alpha && alpha) || (mode == ChannelMode::Auto && alpha);
  const bool want_color_mask = mode != ChannelMode::Alpha;
  out.color = BitMask(w, h);
  if (want_alpha_mask && mode == ChannelMode::Auto) out.alpha = BitMask(w, h);
  BitMask& alpha_target = mode == ChannelMode::Auto ? out.alpha : out.color;
  bool non_opaque = false;
  for (int y = 0; y < h; ++y) {
    const T* p = pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * static_cast<std::size_t>(n);
    for (int x = 0; x < w; ++x, p += n) {
      std::int64_t r = p[0], g = n >= 3 ? p[1] : p[0], b = n >= 3 ? p[2] : p[0];
      if (alpha) {
        std::int64_t a = p[n - 1];
        if (a < full) non_opaque = true;
        if (want_alpha_mask && a >= cut) alpha_target.set(x, y);
      }
      if (!want_color_mask) continue;
      bool fg = mode == ChannelMode::Luma ? (2126 * r + 7152 * g + 722 * b >= luma_cut)
                                          : (std::max({r, g, b}) >= cut);
      if (fg) out.color.set(x, y);
    }
  }
  // Alpha mode on a file without alpha: the whole image is opaque, so all foreground.
  if (mode == ChannelMode::Alpha && !alpha)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) out.color.set(x, y);
  out.alpha_non_opaque = non_opaque;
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
  const int len = static_cast<int>(data.size());
  // Masks are never flipped, whatever another part of the program set globally.
  stbi_set_flip_vertically_on_load_thread(0);
  DecodedFrame out;
  int comp = 0;
  if (!stbi_info_from_memory(data.data(), len, &out.width, &out.height, &comp))
    fail(path, frame, std::string("not a readable image (") + stbi_failure_reason() + ")");
  const std::int64_t pixels = std::int64_t{out.width} * out.height;
  if (pixels > max_pixels)
    fail(path, frame, "frame too large: " + std::to_string(out.width) + "x" + std::to_string(out.height) + " = " +
                          std::to_string(pixels) + " pixels, the limit is " + std::to_string(max_pixels) + " pixels");
  if (out.width <= 0 || out.height <= 0) fail(path, frame, "image has no pixels");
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
