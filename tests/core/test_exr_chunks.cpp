// The direct OpenEXR chunk path (uncompressed, RLE, ZIPS, ZIP, PIZ and PXR24, scanline and tiled)
// against OpenEXR's own decode: files written with OpenEXR (random mattes and noise,
// odd sizes and tiles, data windows off the origin, several channels of mixed types),
// read back by OpenEXR and thresholded, must give the direct path's mask bit for bit;
// and a damaged chunk either decodes as OpenEXR decodes it or fails as OpenEXR fails.
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>
#include <half.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "input/exr_chunks.h"
#include "input/exr_header.h"
#include "input/mask_decode.h"
#include "mask_test_support.h"
#include "matte_writers.h"
#include "tutrace/error.h"

namespace tutrace {
namespace {

using testing::TempDir;

struct Layout {
  int width = 0, height = 0;                     // display window from (0, 0)
  int data_x0 = 0, data_y0 = 0, data_w = 0, data_h = 0;
  int tile_w = 0, tile_h = 0;                    // 0: scanlines
  Imf::Compression compression = Imf::PIZ_COMPRESSION;
  std::vector<std::pair<std::string, int>> channels;  // name, Imf::PixelType
  bool ramp = false;  // smooth bit patterns, a different one at almost every pixel
};

// Over 1 << 14 distinct words in a chunk that still compresses: PIZ's 16-bit wavelet.
float rampValue(int x, int y, bool is_half) {
  const auto p = static_cast<std::uint32_t>(x * 15 + y / 2);  // below the half infinity, 0x7c00
  if (!is_half) return std::bit_cast<float>(0x3f000000u - 15000u + p);
  half h;
  h.setBits(static_cast<unsigned short>(p));
  return static_cast<float>(h);
}

// A matte with flat regions, soft edges and, in `noise` of the blocks, random values
// and bit patterns (negative, infinite, NaN): many distinct words in a chunk.
std::vector<float> randomValues(int w, int h, double noise, std::mt19937& rng) {
  std::vector<float> v(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double cx = unit(rng) * w, cy = unit(rng) * h, r = (0.2 + 0.5 * unit(rng)) * std::max(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double d = std::hypot(x - cx, y - cy);
      float value = static_cast<float>(std::clamp((r - d) / 3.0, 0.0, 1.0));
      if (((x / 8) * 31 + (y / 8) * 17) % 100 < noise * 100) {
        const std::uint32_t bits = static_cast<std::uint32_t>(rng());
        half pattern;
        pattern.setBits(static_cast<unsigned short>(bits >> 16));
        value = bits % 4 == 0 ? static_cast<float>(unit(rng) * 1.5 - 0.25)
                : bits % 4 == 3 ? std::bit_cast<float>(bits)
                                : static_cast<float>(pattern);
        if (bits % 7 == 0) value = static_cast<float>(half::posInf());
      }
      v[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = value;
    }
  return v;
}

// Writes the file; every channel gets its own random values.
void writeLayout(const std::string& path, const Layout& l, double noise, std::mt19937& rng) {
  testing::ExrSpec spec;
  spec.width = l.width, spec.height = l.height;
  spec.data_x0 = l.data_x0, spec.data_y0 = l.data_y0, spec.data_width = l.data_w, spec.data_height = l.data_h;
  spec.tiled = l.tile_w > 0;
  spec.tile_width = l.tile_w, spec.tile_height = l.tile_h;
  spec.compression = l.compression;
  for (const auto& [name, type] : l.channels) {
    std::vector<float> values = randomValues(l.data_w, l.data_h, noise, rng);
    if (type == Imf::UINT)
      for (float& v : values) v = static_cast<float>(rng() % 70000);
    if (l.ramp)
      for (int i = 0; i < l.data_w * l.data_h; ++i)
        values[static_cast<std::size_t>(i)] = rampValue(i % l.data_w, i / l.data_w, type == Imf::HALF);
    spec.channels.push_back({name, std::move(values), type});
  }
  std::string error;
  ASSERT_TRUE(testing::writeExr(path, spec, &error)) << error;
}

// OpenEXR's decode of one channel, as floats over the data window.
struct OpenExrPlane {
  Imath::Box2i data, display;
  std::vector<float> values;

  BitMask mask(float threshold) const {
    BitMask m(display.max.x + 1, display.max.y + 1);
    const int w = data.max.x - data.min.x + 1;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const int fx = data.min.x + static_cast<int>(i % static_cast<std::size_t>(w));
      const int fy = data.min.y + static_cast<int>(i / static_cast<std::size_t>(w));
      if (fx >= 0 && fy >= 0 && fx < m.width() && fy < m.height() && values[i] >= threshold) m.set(fx, fy);
    }
    return m;
  }
};

// nullopt if OpenEXR throws.
std::optional<OpenExrPlane> openExrPlane(const std::string& path, const std::string& channel) {
  try {
    Imf::InputFile file(path.c_str());
    OpenExrPlane plane{file.header().dataWindow(), file.header().displayWindow(), {}};
    const auto w = static_cast<std::size_t>(plane.data.max.x - plane.data.min.x + 1);
    plane.values.resize(w * static_cast<std::size_t>(plane.data.max.y - plane.data.min.y + 1));
    Imf::FrameBuffer buffer;
    buffer.insert(channel, Imf::Slice::Make(Imf::FLOAT, plane.values.data(), plane.data, sizeof(float), sizeof(float) * w));
    file.setFrameBuffer(buffer);
    file.readPixels(plane.data.min.y, plane.data.max.y);
    return plane;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The direct path's mask, or nullopt when it leaves the file to OpenEXR.
std::optional<BitMask> directMask(const std::string& path, const std::string& channel, float threshold) {
  const std::string bytes = testing::readFile(path);
  const detail::ByteSource source(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), path, 0);
  const detail::ExrHeader h = detail::readExrHeader(source);
  std::size_t c = 0;
  while (c < h.channels.size() && h.channels[c].name != channel) ++c;
  if (!detail::exrChunksFit(h, c, threshold)) return std::nullopt;
  BitMask mask(static_cast<int>(h.display.width()), static_cast<int>(h.display.height()));
  if (!detail::decodeExrChunks(h, c, threshold, source, mask)) return std::nullopt;
  return mask;
}

// Where the chunks start: past the header and the offset table.
std::size_t chunksStart(const std::string& path, const std::string& bytes) {
  const detail::ByteSource source(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), path, 0);
  const detail::ExrHeader h = detail::readExrHeader(source);
  const std::int64_t rows = h.tiled ? h.tile_height : detail::linesPerChunk(h.compression);
  const std::int64_t columns = h.tiled ? (h.data.width() + h.tile_width - 1) / h.tile_width : 1;
  return static_cast<std::size_t>(h.table_offset + 8 * columns * ((h.data.height() + rows - 1) / rows));
}

std::string describe(const Layout& l) {
  return std::to_string(l.width) + "x" + std::to_string(l.height) + " data " + std::to_string(l.data_x0) + "," +
         std::to_string(l.data_y0) + " " + std::to_string(l.data_w) + "x" + std::to_string(l.data_h) + " tiles " +
         std::to_string(l.tile_w) + "x" + std::to_string(l.tile_h) + " compression " + std::to_string(l.compression);
}

std::vector<Layout> layouts() {
  std::vector<Layout> all;
  const int kHalf = Imf::HALF, kFloat = Imf::FLOAT, kUint = Imf::UINT;
  const std::vector<std::vector<std::pair<std::string, int>>> channel_sets = {
      {{"A", kHalf}}, {{"A", kFloat}}, {{"A", kHalf}, {"B", kFloat}, {"G", kHalf}, {"R", kFloat}},
      {{"A", kFloat}, {"B", kUint}, {"G", kHalf}}};
  struct Size {
    int w, h, x0, y0, dw, dh;
  };
  const Size sizes[] = {{1, 1, 0, 0, 1, 1},         {5, 3, 0, 0, 5, 3},          {37, 33, 0, 0, 37, 33},
                        {70, 50, 12, 9, 31, 25},   {64, 40, -7, -5, 80, 51},    {123, 47, 3, -2, 117, 47},
                        {200, 70, 0, 0, 200, 70}};
  const int tiles[][2] = {{0, 0}, {16, 16}, {7, 5}, {64, 64}, {100, 3}};
  int k = 0;
  for (const Imf::Compression compression : {Imf::PIZ_COMPRESSION, Imf::ZIP_COMPRESSION, Imf::ZIPS_COMPRESSION,
                                             Imf::RLE_COMPRESSION, Imf::PXR24_COMPRESSION, Imf::NO_COMPRESSION})
    for (const Size& s : sizes)
      for (const auto& tile : tiles) {
        if (tile[0] > 2 * s.dw + 64 || tile[1] > 2 * s.dh + 64) continue;  // refused as hostile (exr_header.h)
        Layout l{s.w, s.h, s.x0, s.y0, s.dw, s.dh, tile[0], tile[1], compression, channel_sets[static_cast<std::size_t>(k++ % 4)]};
        all.push_back(l);
      }
  // Chunks of over 1 << 14 distinct words: PIZ's 16-bit wavelet.
  all.push_back({2000, 40, 0, 0, 2000, 40, 0, 0, Imf::PIZ_COMPRESSION, {{"A", kHalf}}, true});
  all.push_back({1500, 40, 0, 0, 1500, 40, 0, 0, Imf::PIZ_COMPRESSION, {{"A", kFloat}}, true});
  all.push_back({1200, 70, 0, 0, 1200, 70, 1100, 70, Imf::PIZ_COMPRESSION, {{"A", kHalf}, {"Z", kFloat}}, true});
  return all;
}

TEST(ExrChunks, DirectPathMatchesOpenExrPixelForPixel) {
  TempDir dir;
  std::mt19937 rng(1234);
  int direct = 0;
  for (const Layout& l : layouts()) {
    for (const double noise : {0.0, 0.3, 1.0}) {
      const std::string path = dir.file("m.exr");
      ASSERT_NO_FATAL_FAILURE(writeLayout(path, l, noise, rng));
      for (const auto& channel : l.channels) {
        if (channel.second == Imf::UINT) continue;  // not a matte: left to OpenEXR
        const std::optional<OpenExrPlane> plane = openExrPlane(path, channel.first);
        ASSERT_TRUE(plane) << describe(l);
        for (const float threshold : {0.5f, 1e-3f, 1.0f}) {
          const std::optional<BitMask> ours = directMask(path, channel.first, threshold);
          const BitMask theirs = plane->mask(threshold);
          ASSERT_TRUE(ours) << describe(l) << " channel " << channel.first << " noise " << noise;
          ASSERT_EQ(*ours, theirs) << describe(l) << " channel " << channel.first << " noise " << noise << " threshold "
                                   << threshold;
          ++direct;
        }
        detail::DecodeOptions options;
        options.channel_name = channel.first;
        ASSERT_EQ(detail::decodeFrame(path, 0, options).color, plane->mask(0.5f)) << describe(l);
      }
    }
  }
  EXPECT_GT(direct, 1000);
}

// Bytes changed anywhere in the chunks: the loader's mask is OpenEXR's, or both fail.
TEST(ExrChunks, DamagedChunksDecodeOrFailAsOpenExrDoes) {
  TempDir dir;
  std::mt19937 rng(99);
  const int kHalf = Imf::HALF, kFloat = Imf::FLOAT, kUint = Imf::UINT;
  const Layout cases[] = {{123, 47, 3, -2, 117, 47, 0, 0, Imf::PIZ_COMPRESSION, {{"A", kHalf}, {"B", kFloat}}},
                          {70, 50, 0, 0, 70, 50, 16, 16, Imf::PIZ_COMPRESSION, {{"A", kHalf}}},
                          {70, 50, 0, 0, 70, 50, 16, 16, Imf::ZIP_COMPRESSION, {{"A", kFloat}}},
                          {123, 47, 3, -2, 117, 47, 0, 0, Imf::RLE_COMPRESSION, {{"A", kHalf}, {"B", kFloat}}},
                          {70, 50, 0, 0, 70, 50, 16, 16, Imf::PXR24_COMPRESSION, {{"A", kFloat}, {"B", kUint}, {"C", kHalf}}}};
  int damaged = 0, decoded = 0;
  for (const Layout& l : cases) {
    const std::string clean = dir.file("clean.exr");
    ASSERT_NO_FATAL_FAILURE(writeLayout(clean, l, 0.3, rng));
    const std::string bytes = testing::readFile(clean);
    const std::size_t header_end = chunksStart(clean, bytes);
    for (int trial = 0; trial < 150; ++trial) {
      std::string edited = bytes;
      const int edits = 1 + trial % 3;
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = header_end + rng() % (bytes.size() - header_end);
        edited[at] = static_cast<char>(trial % 2 == 0 ? edited[at] ^ (1 << (rng() % 8)) : static_cast<char>(rng()));
      }
      const std::string path = dir.file("d" + std::to_string(trial) + ".exr");
      testing::writeFile(path, edited);
      const std::optional<OpenExrPlane> plane = openExrPlane(path, "A");
      const std::optional<BitMask> theirs = plane ? std::optional<BitMask>(plane->mask(0.5f)) : std::nullopt;
      std::optional<BitMask> ours;
      try {
        ours = detail::decodeFrame(path, 0, detail::DecodeOptions{}).color;
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      }
      ++damaged;
      if (ours) ++decoded;
      ASSERT_EQ(ours.has_value(), theirs.has_value()) << describe(l) << " trial " << trial;
      if (ours) {
        ASSERT_EQ(*ours, *theirs) << describe(l) << " trial " << trial;
      }
    }
  }
  EXPECT_EQ(damaged, 750);
  EXPECT_GT(decoded, 0);
}

}  // namespace
}  // namespace tutrace
