#include "input/exr_chunks.h"

#include <Imath/half.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "input/image_bytes.h"
#include "input/exr_piz.h"
#include "input/exr_pxr24.h"
#include "input/exr_rle.h"
#include "input/exr_zip.h"
#include "support/simd.h"

namespace tutrace::detail {
namespace {

constexpr int kNone = 0, kRle = 1, kZips = 2, kZip = 3, kPiz = 4, kPxr24 = 5;

// Up to 64 samples' test bits, sample i in bit i.
std::uint64_t testSamples(const ExrSampleTest& test, const unsigned char* p, int count) {
  std::uint64_t bits = 0;
  int i = 0;
  if (test.half) {
#if TUTRACE_SSE2
    // Patterns up to 0x7fff compare the same signed; the rest (negative values) fail.
    const __m128i lo = _mm_set1_epi16(static_cast<short>(test.half_lo - 1));
    const __m128i hi = _mm_set1_epi16(static_cast<short>(test.half_hi + 1));
    for (; i + 16 <= count; i += 16) {
      const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 2 * i));
      const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 2 * i + 16));
      const __m128i pass_a = _mm_and_si128(_mm_cmpgt_epi16(a, lo), _mm_cmplt_epi16(a, hi));
      const __m128i pass_b = _mm_and_si128(_mm_cmpgt_epi16(b, lo), _mm_cmplt_epi16(b, hi));
      bits |= std::uint64_t{static_cast<std::uint16_t>(_mm_movemask_epi8(_mm_packs_epi16(pass_a, pass_b)))} << i;
    }
#endif
    for (; i < count; ++i) {
      const unsigned v = p[2 * i] | unsigned{p[2 * i + 1]} << 8;
      bits |= std::uint64_t{v >= test.half_lo && v <= test.half_hi} << i;
    }
    return bits;
  }
#if TUTRACE_SSE2
  const __m128 cut = _mm_set1_ps(test.cut);
  for (; i + 4 <= count; i += 4) {
    const __m128 v = _mm_loadu_ps(reinterpret_cast<const float*>(p + 4 * i));
    bits |= std::uint64_t{static_cast<unsigned>(_mm_movemask_ps(_mm_cmpge_ps(v, cut)))} << i;
  }
#endif
  for (; i < count; ++i) {
    float v;
    std::memcpy(&v, p + 4 * i, 4);
    bits |= std::uint64_t{v >= test.cut} << i;
  }
  return bits;
}

}  // namespace

ExrSampleTest exrSampleTest(bool half, double threshold) {
  ExrSampleTest test;
  test.half = half;
  test.cut = static_cast<float>(threshold);
  // The smallest pattern in [0, +inf] whose value passes; the values grow with the patterns.
  std::uint32_t lo = 0, hi = 0x7c01;
  while (lo < hi) {
    const std::uint32_t mid = (lo + hi) / 2;
    if (imath_half_to_float(static_cast<imath_half_bits_t>(mid)) >= test.cut) hi = mid;
    else lo = mid + 1;
  }
  if (lo <= 0x7c00) test.half_lo = static_cast<std::uint16_t>(lo), test.half_hi = 0x7c00;
  return test;
}

void testExrSamples(const ExrSampleTest& test, const unsigned char* p, std::int64_t count, std::uint64_t* row,
                    std::int64_t x) {
  const int sample_bytes = test.half ? 2 : 4;
  for (std::int64_t i = 0; i < count; i += 64) {
    const int n = static_cast<int>(std::min<std::int64_t>(64, count - i));
    const std::uint64_t bits = testSamples(test, p + i * sample_bytes, n);
    if (bits == 0) continue;
    const std::int64_t at = x + i;
    const int shift = static_cast<int>(at & 63);
    row[at >> 6] |= bits << shift;
    if (shift != 0 && shift + n > 64) row[(at >> 6) + 1] |= bits >> (64 - shift);
  }
}

namespace {

// Reads the file in windows: the offset table and the chunks are many small reads.
class ChunkReader {
 public:
  explicit ChunkReader(const ByteSource& source) : source_(source) {}
  // `count` bytes at `offset`, or nullptr past the end; valid until the next call.
  const unsigned char* read(std::int64_t offset, std::size_t count) {
    if (offset < 0 || offset > source_.size() || static_cast<std::int64_t>(count) > source_.size() - offset) return nullptr;
    if (offset >= start_ && offset + static_cast<std::int64_t>(count) <= start_ + static_cast<std::int64_t>(window_.size()))
      return window_.data() + (offset - start_);
    window_.resize(std::max(count, kWindowBytes));
    window_.resize(source_.read(offset, window_.data(), window_.size()));
    start_ = offset;
    return window_.size() >= count ? window_.data() : nullptr;
  }

 private:
  static constexpr std::size_t kWindowBytes = 256 * 1024;
  const ByteSource& source_;
  std::vector<unsigned char> window_;
  std::int64_t start_ = 0;
};

// One chunk's pixels: `rows` lines of `width` pixels from (x0, y0) of the data window.
struct ChunkBox {
  std::int64_t x0 = 0, y0 = 0, width = 0, rows = 0;
};

// A chunk's test bits: row after row, ceil(width / 64) words a row, sample i of a row in
// bit i % 64 of word i / 64.
struct ChunkBits {
  std::vector<unsigned char> packed;  // the stored chunk they came from
  std::int64_t width = 0, rows = 0;
  std::vector<std::uint64_t> bits;
};

// The bits of recent chunks by their stored bytes: mattes repeat whole chunks (tiles
// of 0 or of 1 above all), and the same bytes of a chunk of the same size decode to the
// same samples, so a repeated chunk costs a compare instead of a decode.
class ChunkBitsCache {
 public:
  static constexpr std::size_t kMaxPackedBytes = 2048;  // bigger chunks hardly repeat
  const ChunkBits* find(const unsigned char* packed, std::size_t bytes, const ChunkBox& box) const {
    for (const ChunkBits& c : entries_)
      if (c.width == box.width && c.rows == box.rows && c.packed.size() == bytes &&
          std::memcmp(c.packed.data(), packed, bytes) == 0)
        return &c;
    return nullptr;
  }
  // The entry to fill next, the oldest one.
  ChunkBits& next(const unsigned char* packed, std::size_t bytes, const ChunkBox& box) {
    if (entries_.size() < kEntries) entries_.emplace_back();
    ChunkBits& c = entries_[next_++ % kEntries];
    c.packed.assign(packed, packed + bytes);
    c.width = box.width;
    c.rows = box.rows;
    return c;
  }

 private:
  static constexpr std::size_t kEntries = 8;
  std::vector<ChunkBits> entries_;
  std::size_t next_ = 0;
};

// ORs `bits` into a mask row with bit 0 at pixel `x` (maybe left of the row); the bits
// set are all inside the row.
void orBits(std::uint64_t* row, std::int64_t x, std::uint64_t bits) {
  if (bits == 0) return;
  if (x < 0) {
    if (x <= -64) return;
    bits >>= -x;
    x = 0;
  }
  const int shift = static_cast<int>(x & 63);
  row[x >> 6] |= bits << shift;
  if (shift != 0 && (bits >> (64 - shift)) != 0) row[(x >> 6) + 1] |= bits >> (64 - shift);
}

class ChunkDecoder {
 public:
  ChunkDecoder(const ExrHeader& h, std::size_t channel, double threshold, const ByteSource& source, BitMask& mask)
      : h_(h), reader_(source), mask_(mask), test_(exrSampleTest(h.channels[channel].type == 1, threshold)) {
    for (std::size_t c = 0; c < h.channels.size(); ++c) {
      const ExrChannel& each = h.channels[c];
      if (c < channel) {
        channel_bytes_before_ += each.bytes;
        pxr24_.planes_before += pxr24Planes(each.type);
      }
      pixel_bytes_ += each.bytes;
      pxr24_.pixel_planes += pxr24Planes(each.type);
    }
    pxr24_.type = h.channels[channel].type;
  }

  bool run() {
    std::int64_t columns = 1, chunk_rows = linesPerChunk(h_.compression);
    if (h_.tiled) {
      columns = (h_.data.width() + h_.tile_width - 1) / h_.tile_width;
      chunk_rows = h_.tile_height;
    }
    const std::int64_t chunks = columns * ((h_.data.height() + chunk_rows - 1) / chunk_rows);
    const unsigned char* table = reader_.read(h_.table_offset, static_cast<std::size_t>(chunks) * 8);
    if (!table) return false;
    offsets_.assign(static_cast<std::size_t>(chunks), 0);
    for (std::size_t i = 0; i < offsets_.size(); ++i) offsets_[i] = littleEndian64(table + 8 * i);
    for (std::int64_t i = 0; i < chunks; ++i) {
      ChunkBox box;
      box.x0 = h_.data.x0 + (h_.tiled ? i % columns * h_.tile_width : 0);
      box.y0 = h_.data.y0 + i / columns * chunk_rows;
      box.width = h_.tiled ? std::min(h_.tile_width, h_.data.x1 - box.x0 + 1) : h_.data.width();
      box.rows = std::min(chunk_rows, h_.data.y1 - box.y0 + 1);
      if (!chunk(i, i % columns, i / columns, box)) return false;
    }
    return true;
  }

 private:
  bool chunk(std::int64_t index, std::int64_t tile_x, std::int64_t tile_y, const ChunkBox& box) {
    const std::uint64_t offset = offsets_[static_cast<std::size_t>(index)];
    const std::size_t head_bytes = h_.tiled ? 20 : 8;
    if (offset > static_cast<std::uint64_t>(INT64_MAX)) return false;
    const unsigned char* head = reader_.read(static_cast<std::int64_t>(offset), head_bytes);
    if (!head) return false;
    if (h_.tiled ? littleEndianInt32(head) != tile_x || littleEndianInt32(head + 4) != tile_y ||
                       littleEndianInt32(head + 8) != 0 || littleEndianInt32(head + 12) != 0
                 : littleEndianInt32(head) != box.y0)
      return false;
    const std::int32_t packed_bytes = littleEndianInt32(head + head_bytes - 4);
    const auto raw_bytes = static_cast<std::size_t>(box.rows * box.width * pixel_bytes_);
    if (packed_bytes <= 0 || static_cast<std::size_t>(packed_bytes) > raw_bytes) return false;
    const auto bytes = static_cast<std::size_t>(packed_bytes);
    const unsigned char* packed = reader_.read(static_cast<std::int64_t>(offset + head_bytes), bytes);
    if (!packed) return false;
    const bool cached = bytes <= ChunkBitsCache::kMaxPackedBytes;
    if (cached)
      if (const ChunkBits* hit = cache_.find(packed, bytes, box)) return place(*hit, box), true;
    const unsigned char* lines = samples(packed, bytes, raw_bytes, box);
    if (!lines) return false;
    ChunkBits& bits = cached ? cache_.next(packed, bytes, box) : bits_;
    const std::int64_t words = (box.width + 63) / 64;
    bits.bits.assign(static_cast<std::size_t>(box.rows * words), 0);
    for (std::int64_t r = 0; r < box.rows; ++r)
      testExrSamples(test_, lines + r * line_stride_, box.width, bits.bits.data() + r * words, 0);
    place(bits, box);
    return true;
  }

  // The channel's samples of the chunk, row r at `line_stride_ * r`; nullptr on data that
  // does not decode.
  const unsigned char* samples(const unsigned char* packed, std::size_t bytes, std::size_t raw_bytes,
                               const ChunkBox& box) {
    line_stride_ = box.width * pixel_bytes_;
    const std::int64_t before = channel_bytes_before_ * box.width;
    // A chunk that would not shrink is stored as it is, whatever the compression.
    if (bytes == raw_bytes) return packed + before;
    if (h_.compression == kZips || h_.compression == kZip) {
      const unsigned char* raw = zip_.inflate(packed, bytes, raw_bytes);
      return raw ? raw + before : nullptr;
    }
    if (h_.compression == kRle) {
      const unsigned char* raw = rle_.decode(packed, bytes, raw_bytes);
      return raw ? raw + before : nullptr;
    }
    const int sample_bytes = test_.half ? 2 : 4;
    line_stride_ = box.width * sample_bytes;
    if (h_.compression == kPxr24) return pxr24_decoder_.decode(packed, bytes, box.width, box.rows, pxr24_);
    if (h_.compression != kPiz) return nullptr;
    return piz_.decode(packed, bytes, box.width, box.rows, {sample_bytes / 2, channel_bytes_before_ / 2, pixel_bytes_ / 2});
  }

  // ORs a chunk's bits into the mask, inside the display window.
  void place(const ChunkBits& chunk, const ChunkBox& box) {
    const std::int64_t first = std::max<std::int64_t>(0, h_.display.x0 - box.x0);
    const std::int64_t last = std::min(box.width - 1, h_.display.x1 - box.x0);
    if (first > last) return;
    const std::int64_t words = (box.width + 63) / 64, x = box.x0 - h_.display.x0;
    for (std::int64_t r = 0; r < box.rows; ++r) {
      const std::int64_t y = box.y0 + r;
      if (y < h_.display.y0 || y > h_.display.y1) continue;
      std::uint64_t* row = mask_.row(static_cast<int>(y - h_.display.y0));
      const std::uint64_t* bits = chunk.bits.data() + r * words;
      for (std::int64_t k = first / 64; k <= last / 64; ++k) {
        std::uint64_t b = bits[k];
        if (k == first / 64) b &= ~std::uint64_t{0} << (first % 64);
        if (k == last / 64) b &= ~std::uint64_t{0} >> (63 - last % 64);
        orBits(row, x + 64 * k, b);
      }
    }
  }

  const ExrHeader& h_;
  ChunkReader reader_;
  BitMask& mask_;
  ExrSampleTest test_;
  std::int64_t channel_bytes_before_ = 0, pixel_bytes_ = 0, line_stride_ = 0;
  std::vector<std::uint64_t> offsets_;
  ZipChunkInflater zip_;
  RleChunkDecoder rle_;
  PizChunkDecoder piz_;
  Pxr24Channel pxr24_{2, 0, 0};
  Pxr24ChunkDecoder pxr24_decoder_;
  ChunkBitsCache cache_;
  ChunkBits bits_;
};

}  // namespace

bool exrSamplesTestable(const ExrHeader& h, std::size_t channel, double threshold) {
  if (std::endian::native != std::endian::little) return false;  // the samples are read as stored
  if (channel >= h.channels.size() || !(threshold > 0.0) || !std::isfinite(threshold)) return false;
  return h.channels[channel].type == 1 || h.channels[channel].type == 2;
}

bool exrChunksFit(const ExrHeader& h, std::size_t channel, double threshold) {
  const bool compression = h.compression >= kNone && h.compression <= kPxr24;
  // The chunks hold the channels sorted by name, as OpenEXR lists them; a file whose
  // list is not sorted (or names a channel twice) is left to OpenEXR.
  const bool sorted = std::adjacent_find(h.channels.begin(), h.channels.end(), [](const ExrChannel& a, const ExrChannel& b) {
                        return a.name >= b.name;
                      }) == h.channels.end();
  return exrSamplesTestable(h, channel, threshold) && compression && sorted && (!h.tiled || h.level_mode == 0);
}

bool decodeExrChunks(const ExrHeader& h, std::size_t channel, double threshold, const ByteSource& source,
                     BitMask& mask) {
  return ChunkDecoder(h, channel, threshold, source, mask).run();
}

}  // namespace tutrace::detail
