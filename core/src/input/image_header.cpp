#include "input/image_header.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "input/png_check.h"

namespace tutrace::detail {
namespace {

constexpr int kMaxSide = 1 << 24;  // stb_image's own limit on either side
constexpr std::int64_t kMaxPnmHeaderBytes = 1 << 20;

int bitCount(std::uint32_t v) {
  int n = 0;
  for (; v; v &= v - 1) ++n;
  return n;
}

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// Reads `count` bytes at `offset` or fails: the header itself is cut short.
template <std::size_t N>
std::array<unsigned char, N> headerBytes(const ByteSource& source, std::int64_t offset, std::size_t count,
                                         const char* format) {
  std::array<unsigned char, N> bytes{};
  if (source.read(offset, bytes.data(), count) != count)
    source.fail(std::string("truncated ") + format + " (the file ends inside its header, " +
                std::to_string(source.size()) + " bytes)");
  return bytes;
}

// --- PNG ---------------------------------------------------------------------------

ImageHeader readPng(const ByteSource& source) {
  ImageHeader h;
  h.format = ImageFormat::Png;
  std::int64_t pos = 8;
  auto chunk = headerBytes<8>(source, pos, 8, "PNG");
  if (std::equal(chunk.begin() + 4, chunk.end(), "CgBI")) {
    h.png_raw_deflate = true;
    pos += 12 + bigEndian32(chunk.data());
    chunk = headerBytes<8>(source, pos, 8, "PNG");
  }
  if (!std::equal(chunk.begin() + 4, chunk.end(), "IHDR") || bigEndian32(chunk.data()) != 13)
    source.fail("corrupt PNG (the first chunk is not a 13-byte IHDR)");
  const auto ihdr = headerBytes<13>(source, pos + 8, 13, "PNG");
  const std::uint32_t width = bigEndian32(ihdr.data()), height = bigEndian32(ihdr.data() + 4);
  if (width > 0x7fffffffu || height > 0x7fffffffu) source.fail("corrupt PNG (width or height over 2^31)");
  h.width = static_cast<int>(width);
  h.height = static_cast<int>(height);
  h.png_depth = ihdr[8];
  h.png_color_type = ihdr[9];
  const int d = h.png_depth;
  const bool depth_ok = h.png_color_type == 0   ? (d == 1 || d == 2 || d == 4 || d == 8 || d == 16)
                        : h.png_color_type == 3 ? (d == 1 || d == 2 || d == 4 || d == 8)
                        : (h.png_color_type == 2 || h.png_color_type == 4 || h.png_color_type == 6) && (d == 8 || d == 16);
  if (!depth_ok)
    source.fail("corrupt PNG (bit depth " + std::to_string(d) + " with colour type " + std::to_string(h.png_color_type) + ")");
  if (ihdr[10] != 0 || ihdr[11] != 0 || ihdr[12] > 1) source.fail("corrupt PNG (unknown compression, filter or interlace method)");
  h.png_interlaced = ihdr[12] == 1;
  h.bits = d == 16 ? 16 : 8;
  return h;
}

// --- JPEG --------------------------------------------------------------------------

bool isJpegStart(const ByteSource& source) {
  ByteReader r(source);
  if (r.byte() != 0xff) return false;
  int c = r.byte();
  while (c == 0xff) c = r.byte();
  return c == 0xd8;
}

// The frame header (SOFn) of a JPEG, found by walking the markers before it. libjpeg
// reads the file again to decode it; this only learns the size and the components.
ImageHeader readJpeg(const ByteSource& source) {
  ImageHeader h;
  h.format = ImageFormat::Jpeg;
  ByteReader r(source);
  while (r.byte() == 0xff) {
  }  // SOI: 0xff, any fill bytes, 0xd8 (consumed by the loop's last read)
  for (;;) {
    int c = r.byte();
    if (c < 0) source.fail("truncated JPEG (the file ends before the frame header)");
    if (c != 0xff) source.fail("corrupt JPEG (a marker was expected at byte " + std::to_string(r.position() - 1) + ")");
    do c = r.byte(); while (c == 0xff);
    if (c < 0) source.fail("truncated JPEG (the file ends before the frame header)");
    if (c == 0x01 || (c >= 0xd0 && c <= 0xd7)) continue;  // markers without a length
    if (c == 0xd8 || c == 0xd9 || c == 0xda || c == 0x00)
      source.fail("corrupt JPEG (no frame header before the scan data)");
    unsigned char length_bytes[2];
    if (r.read(length_bytes, 2) != 2) source.fail("truncated JPEG (the file ends before the frame header)");
    const int length = (length_bytes[0] << 8) | length_bytes[1];
    if (length < 2) source.fail("corrupt JPEG (bad marker length)");
    const bool is_frame = c >= 0xc0 && c <= 0xcf && c != 0xc4 && c != 0xc8 && c != 0xcc;
    if (!is_frame) {
      r.skip(length - 2);
      continue;
    }
    unsigned char sof[6];
    if (length < 8 || r.read(sof, 6) != 6) source.fail("truncated JPEG (frame header cut short)");
    h.height = (sof[1] << 8) | sof[2];
    h.width = (sof[3] << 8) | sof[4];
    const int components = sof[5];
    if (components == 4)
      source.fail("CMYK JPEG is not supported as a mask (4 colour components); save it as grayscale or RGB");
    if (components != 1 && components != 3)
      source.fail("JPEG with " + std::to_string(components) + " colour components is not supported as a mask");
    return h;
  }
}

// --- BMP (the variants stb_image reads) -------------------------------------------

ImageHeader readBmp(const ByteSource& source) {
  ImageHeader h;
  h.format = ImageFormat::Bmp;
  const auto file_header = headerBytes<18>(source, 0, 18, "BMP");
  const auto offset = static_cast<std::int32_t>(littleEndian32(file_header.data() + 10));
  const std::uint32_t header_size = littleEndian32(file_header.data() + 14);
  if (header_size != 12 && header_size != 40 && header_size != 56 && header_size != 108 && header_size != 124)
    source.fail("BMP with a " + std::to_string(header_size) + "-byte info header is not supported");
  if (offset < 0) source.fail("corrupt BMP (negative data offset)");
  // The info header, plus room for the three bit-field masks that may follow a 40- or
  // 56-byte one (read below only when they are there).
  auto info = headerBytes<136>(source, 14, header_size, "BMP");
  const unsigned char* p = info.data() + 4;
  std::int64_t width = 0, height = 0;
  int planes = 0, bpp = 0, compression = 0;
  if (header_size == 12) {
    width = littleEndian16(p);
    height = littleEndian16(p + 2);
    planes = static_cast<int>(littleEndian16(p + 4));
    bpp = static_cast<int>(littleEndian16(p + 6));
  } else {
    width = static_cast<std::int32_t>(littleEndian32(p));
    height = static_cast<std::int32_t>(littleEndian32(p + 4));
    planes = static_cast<int>(littleEndian16(p + 8));
    bpp = static_cast<int>(littleEndian16(p + 10));
    compression = static_cast<std::int32_t>(littleEndian32(p + 12));
  }
  if (planes != 1) source.fail("corrupt BMP (" + std::to_string(planes) + " colour planes)");
  if (compression == 1 || compression == 2) source.fail("RLE-compressed BMP is not supported");
  if (compression != 0 && compression != 3) source.fail("BMP compression " + std::to_string(compression) + " is not supported");
  if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32)
    source.fail("BMP with " + std::to_string(bpp) + " bits per pixel is not supported");
  if (compression == 3 && bpp != 16 && bpp != 32) source.fail("corrupt BMP (bit fields with " + std::to_string(bpp) + " bits per pixel)");
  // Colour masks as stb_image takes them.
  std::uint32_t masks[4] = {0, 0, 0, 0};  // r, g, b, a
  std::int64_t header_end = 14 + header_size;
  if (compression == 0 && (bpp == 16 || bpp == 32)) {
    if (bpp == 16) masks[0] = 31u << 10, masks[1] = 31u << 5, masks[2] = 31u;
    else masks[0] = 0xffu << 16, masks[1] = 0xffu << 8, masks[2] = 0xffu, masks[3] = 0xffu << 24;
  } else if (compression == 3) {
    if (header_size < 108) {
      const auto extra = headerBytes<12>(source, 14 + header_size, 12, "BMP");
      std::copy(extra.begin(), extra.end(), info.begin() + header_size);
    }
    const unsigned char* m = info.data() + (header_size >= 108 ? 40 : header_size);
    for (int i = 0; i < (header_size >= 108 ? 4 : 3); ++i) masks[i] = littleEndian32(m + 4 * i);
    if (header_size < 108) {
      header_end += 12;
      if (masks[0] == masks[1] && masks[1] == masks[2]) source.fail("corrupt BMP (identical colour masks)");
    }
  }
  if (width <= 0 || height == 0) source.fail("image has no pixels");
  if (height == INT32_MIN) source.fail("corrupt BMP (height)");
  height = std::abs(height);  // negative: rows stored top-down
  h.width = static_cast<int>(width);
  h.height = static_cast<int>(height);
  if (width > kMaxSide || height > kMaxSide) return h;  // checkFrameSize refuses it
  // stb_image sizes an OS/2 palette 12 bytes short and reads its last entries from
  // uninitialised memory.
  if (header_size == 12 && bpp < 24) source.fail("OS/2 BMP with a colour palette is not supported");
  const std::int64_t palette = bpp < 16 ? (offset - header_end) / 4 : 0;
  if (palette == 0 && offset != header_end) source.fail("corrupt BMP (the pixel data does not start after the header)");
  if (bpp < 16 && (palette <= 0 || palette > 256)) source.fail("corrupt BMP (a palette of " + std::to_string(palette) + " colours)");
  const bool easy = bpp == 24 || (bpp == 32 && masks[2] == 0xff && masks[1] == 0xff00 && masks[0] == 0xff0000 &&
                                  masks[3] == 0xff000000u);
  if (bpp >= 16 && !easy) {
    if (!masks[0] || !masks[1] || !masks[2]) source.fail("corrupt BMP (a colour mask is empty)");
    for (std::uint32_t m : masks)
      if (bitCount(m) > 8) source.fail("corrupt BMP (a colour mask wider than 8 bits)");
  }
  const std::int64_t row = bpp == 1 ? (width + 7) / 8 : bpp == 4 ? (width + 1) / 2 : width * (bpp / 8);
  const std::int64_t stride = (row + 3) / 4 * 4;
  h.data_offset = offset;
  h.data_end = offset + (height - 1) * stride + row;
  h.row_bytes = row;
  h.row_stride = stride;
  if (bpp <= 8) {
    h.index_bits = bpp;
    h.palette_size = static_cast<int>(palette);
  }
  return h;
}

// --- TGA (the variants stb_image reads) -------------------------------------------

// Whether the first 18 bytes are a TGA header stb_image takes (TGA has no signature),
// and where its pixel data lies.
bool readTgaLayout(const std::array<unsigned char, 18>& b, ImageHeader& h) {
  const int colormap_type = b[1], type = b[2], colormap_bits = b[7], bpp = b[16];
  const int width = static_cast<int>(littleEndian16(&b[12])), height = static_cast<int>(littleEndian16(&b[14]));
  const bool indexed = colormap_type == 1;
  if (colormap_type > 1 || width < 1 || height < 1) return false;
  if (indexed) {
    if ((type != 1 && type != 9) || (bpp != 8 && bpp != 16)) return false;
    if (colormap_bits != 8 && colormap_bits != 15 && colormap_bits != 16 && colormap_bits != 24 && colormap_bits != 32)
      return false;
  } else if ((type != 2 && type != 3 && type != 10 && type != 11) ||
             (bpp != 8 && bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32)) {
    return false;
  }
  const int bits = indexed ? colormap_bits : bpp;
  const bool grey = !indexed && (type & 7) == 3;
  const bool rgb16 = bits == 15 || (bits == 16 && !grey);
  const int components = bits == 8 ? 1 : bits == 16 && grey ? 2 : rgb16 ? 3 : bits / 8;
  h.format = ImageFormat::Tga;
  h.width = width;
  h.height = height;
  h.tga_rle = type >= 8;
  h.tga_pixel_bytes = indexed ? bpp / 8 : rgb16 ? 2 : components;
  // stb_image skips the ID field, then the palette (of `components` bytes an entry).
  const std::int64_t palette_entry = rgb16 ? 2 : components;
  h.data_offset = 18 + b[0] + (indexed ? littleEndian16(&b[5]) * palette_entry : 0);
  h.data_end = h.tga_rle ? 0 : h.data_offset + std::int64_t{width} * height * h.tga_pixel_bytes;
  if (indexed) {
    h.index_bits = bpp;
    h.palette_size = static_cast<int>(littleEndian16(&b[5]));
  }
  return true;
}

ImageHeader readTga(const ByteSource& source, const std::array<unsigned char, 18>& b) {
  ImageHeader h;
  readTgaLayout(b, h);
  if (b[1] == 1) {
    if (h.palette_size == 0) source.fail("corrupt TGA (an empty palette)");
    // stb_image would skip this many bytes, not entries, and misplace every colour.
    if (littleEndian16(&b[3]) != 0)
      source.fail("TGA whose palette starts at entry " + std::to_string(littleEndian16(&b[3])) + " is not supported");
  }
  return h;
}

// Palette indices of `count` pixels of `pixel_bytes` bytes each (8- or 16-bit LE).
void checkIndices(const unsigned char* p, std::int64_t count, int pixel_bytes, const ImageHeader& h, const ByteSource& source) {
  for (std::int64_t i = 0; i < count; ++i, p += pixel_bytes) {
    const std::uint32_t index = pixel_bytes == 2 ? littleEndian16(p) : *p;
    if (index >= static_cast<std::uint32_t>(h.palette_size))
      source.fail("corrupt TGA (a palette index of " + std::to_string(index) + ", the palette has " +
                  std::to_string(h.palette_size) + " colours)");
  }
}

// Walks the pixel data as stb_image reads it: without RLE, width x height pixels; with
// RLE, a packet header, then one pixel (a run) or up to the remaining count of pixels
// (a literal packet), until the image is full. Palette indices are checked on the way.
void checkTgaData(const ImageHeader& h, const ByteSource& source) {
  const std::int64_t total = std::int64_t{h.width} * h.height;
  const bool indexed = h.index_bits > 0;
  ByteReader r(source, h.data_offset);
  std::vector<unsigned char> pixels(indexed ? 128 * 2 : 0);
  if (!h.tga_rle) {
    if (source.size() < h.data_end)
      source.fail("truncated TGA (a " + sizeText(h.width, h.height) + " TGA of this kind needs " + std::to_string(h.data_end) +
                  " bytes, the file has " + std::to_string(source.size()) + ")");
    for (std::int64_t done = 0; indexed && done < total; done += 128) {
      const std::int64_t n = std::min<std::int64_t>(128, total - done);
      r.read(pixels.data(), static_cast<std::size_t>(n * h.tga_pixel_bytes));
      checkIndices(pixels.data(), n, h.tga_pixel_bytes, h, source);
    }
    return;
  }
  std::int64_t done = 0;
  while (done < total) {
    const int packet = r.byte();
    const std::int64_t count = 1 + (packet & 127);
    const std::int64_t taken = std::min(count, total - done);
    const std::int64_t listed = (packet & 128) ? 1 : taken;
    const std::int64_t bytes = listed * h.tga_pixel_bytes;
    if (packet < 0 || r.position() + bytes > source.size())
      source.fail("truncated TGA (the RLE data ends after " + std::to_string(done) + " of the " + sizeText(h.width, h.height) +
                  " = " + std::to_string(total) + " pixels)");
    if (indexed) {
      r.read(pixels.data(), static_cast<std::size_t>(bytes));
      checkIndices(pixels.data(), listed, h.tga_pixel_bytes, h, source);
    } else {
      r.skip(bytes);
    }
    done += taken;
  }
}

// A BMP's palette indices, row by row, when the palette is shorter than the index range.
void checkBmpIndices(const ImageHeader& h, const ByteSource& source) {
  if (h.index_bits == 0 || h.palette_size >= (1 << h.index_bits)) return;
  std::vector<unsigned char> row(static_cast<std::size_t>(h.row_bytes));
  for (int y = 0; y < h.height; ++y) {
    source.read(h.data_offset + y * h.row_stride, row.data(), row.size());
    for (int x = 0; x < h.width; ++x) {
      const int bit = x * h.index_bits;
      const int index = (row[static_cast<std::size_t>(bit / 8)] >> (8 - h.index_bits - bit % 8)) & ((1 << h.index_bits) - 1);
      if (index >= h.palette_size)
        source.fail("corrupt BMP (a palette index of " + std::to_string(index) + ", the palette has " +
                    std::to_string(h.palette_size) + " colours)");
    }
  }
}

// --- PGM / PPM ---------------------------------------------------------------------

// The next header number: whitespace and '#' comments before it.
std::int64_t pnmNumber(ByteReader& r, const char* name) {
  int c = r.byte();
  for (;;) {
    if (c == '#')
      while (c >= 0 && c != '\n' && c != '\r') c = r.byte();
    else if (c >= 0 && std::isspace(c))
      c = r.byte();
    else
      break;
    if (r.position() > kMaxPnmHeaderBytes) r.source().fail(std::string(name) + " header longer than 1 MiB");
  }
  if (c < '0' || c > '9') r.source().fail(std::string("corrupt ") + name + " header (a number was expected)");
  std::int64_t value = 0;
  for (; c >= '0' && c <= '9'; c = r.byte()) {
    value = std::min<std::int64_t>(value * 10 + (c - '0'), std::int64_t{1} << 40);
    if (r.position() > kMaxPnmHeaderBytes) r.source().fail(std::string(name) + " header longer than 1 MiB");
  }
  if (c < 0 || !std::isspace(c)) r.source().fail(std::string("corrupt ") + name + " header (no whitespace after a number)");
  return value;
}

ImageHeader readPnm(const ByteSource& source, char kind) {
  if (kind == '1' || kind == '2' || kind == '3') {
    const char* name = kind == '1' ? "PBM" : kind == '2' ? "PGM" : "PPM";
    source.fail(std::string("ASCII ") + name + " (P" + kind + ") is not supported; save it as binary " + name + " (P" +
                static_cast<char>(kind + 3) + ") or PNG");
  }
  if (kind == '4') source.fail("PBM bitmaps (P4) are not supported; save the mask as PGM (P5) or PNG");
  ImageHeader h;
  h.format = ImageFormat::Pnm;
  const char* name = kind == '5' ? "PGM" : "PPM";
  ByteReader r(source, 2);
  const std::int64_t width = pnmNumber(r, name), height = pnmNumber(r, name), maxval = pnmNumber(r, name);
  if (width == 0 || height == 0) source.fail("image has no pixels");
  h.width = static_cast<int>(std::min<std::int64_t>(width, INT32_MAX));
  h.height = static_cast<int>(std::min<std::int64_t>(height, INT32_MAX));
  if (width > kMaxSide || height > kMaxSide) return h;  // checkFrameSize refuses it
  if (maxval == 0) source.fail(std::string("corrupt ") + name + " (maxval 0: no sample can be foreground)");
  if (maxval > 65535) source.fail(std::string("corrupt ") + name + " (maxval " + std::to_string(maxval) + " is over 65535)");
  h.pnm_channels = kind == '5' ? 1 : 3;
  h.pnm_maxval = static_cast<int>(maxval);
  h.bits = maxval > 255 ? 16 : 8;
  h.data_offset = r.position();  // just past the single whitespace after maxval
  h.data_end = h.data_offset + width * height * h.pnm_channels * (h.bits / 8);
  return h;
}

}  // namespace

const char* imageFormatName(const ImageHeader& h) {
  switch (h.format) {
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Bmp: return "BMP";
    case ImageFormat::Tga: return "TGA";
    case ImageFormat::Pnm: return h.pnm_channels == 1 ? "PGM" : "PPM";
  }
  return "image";
}

ImageHeader readImageHeader(const ByteSource& source) {
  if (source.size() == 0) source.fail("empty file (0 bytes)");
  std::array<unsigned char, 18> start{};
  const std::size_t got = source.read(0, start.data(), start.size());
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got >= 8 && std::equal(kPng, kPng + 8, start.begin())) return readPng(source);
  if (isJpegStart(source)) return readJpeg(source);
  if (got >= 2 && start[0] == 'B' && start[1] == 'M') return readBmp(source);
  if (got >= 2 && start[0] == 'P' && start[1] >= '1' && start[1] <= '6') return readPnm(source, static_cast<char>(start[1]));
  ImageHeader tga;
  if (got == start.size() && readTgaLayout(start, tga)) return readTga(source, start);
  source.fail("not a readable image (not a PNG, JPEG, BMP, TGA, PGM or PPM file)");
}

void checkFrameSize(int width, int height, std::int64_t max_pixels, const ByteSource& source) {
  const std::int64_t pixels = std::int64_t{width} * height;
  if (pixels > max_pixels || width > kMaxSide || height > kMaxSide)
    source.fail("frame too large: " + sizeText(width, height) + " = " + std::to_string(pixels) + " pixels, the limit is " +
                std::to_string(std::min<std::int64_t>(max_pixels, std::int64_t{kMaxSide} * kMaxSide)) + " pixels" +
                (width > kMaxSide || height > kMaxSide ? " and " + std::to_string(kMaxSide) + " per side" : ""));
  if (width <= 0 || height <= 0) source.fail("image has no pixels");
}

void checkImageData(const ImageHeader& h, const ByteSource& source) {
  switch (h.format) {
    case ImageFormat::Png: checkPng(h, source); return;
    case ImageFormat::Jpeg: return;
    case ImageFormat::Tga: checkTgaData(h, source); return;
    case ImageFormat::Bmp:
    case ImageFormat::Pnm: break;
  }
  if (source.size() < h.data_end)
    source.fail(std::string("truncated ") + imageFormatName(h) + " (a " + sizeText(h.width, h.height) + " " + imageFormatName(h) +
                " of this kind needs " + std::to_string(h.data_end) + " bytes, the file has " +
                std::to_string(source.size()) + ")");
  if (h.format == ImageFormat::Bmp) checkBmpIndices(h, source);
}

}  // namespace tutrace::detail
