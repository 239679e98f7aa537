#include "input/exr_chunks.h"

#include <Imath/half.h>
#include <libdeflate.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "support/simd.h"

namespace tutrace::detail {
namespace {

constexpr int kNone = 0, kZips = 2, kZip = 3;

std::int32_t readInt32(const unsigned char* p) {
  return static_cast<std::int32_t>(std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
                                   std::uint32_t{p[3]} << 24);
}

std::uint64_t readUint64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | p[i];
  return v;
}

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

// OpenEXR's ZIP filter undone in place: a running sum of the bytes (each stored as the
// difference to the previous one, plus 128), then the two halves interleaved (the low
// bytes of the samples first, then the high ones).
void unpredict(unsigned char* t, std::size_t size) {
  std::size_t i = 1;
  unsigned char last = size > 0 ? t[0] : 0;
#if TUTRACE_SSE2
  const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
  for (; i + 16 <= size; i += 16) {
    __m128i v = _mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(t + i)), bias);
    v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
    v = _mm_add_epi8(v, _mm_set1_epi8(static_cast<char>(last)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(t + i), v);
    last = t[i + 15];
  }
#endif
  for (; i < size; ++i) last = t[i] = static_cast<unsigned char>(last + t[i] - 128);
}

void interleave(const unsigned char* t, std::size_t size, unsigned char* out) {
  const unsigned char* first = t;
  const unsigned char* second = t + (size + 1) / 2;
  std::size_t i = 0;
#if TUTRACE_SSE2
  for (; 2 * i + 32 <= size; i += 16) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(first + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(second + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i), _mm_unpacklo_epi8(a, b));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i + 16), _mm_unpackhi_epi8(a, b));
  }
#endif
  for (; 2 * i < size; ++i) {
    out[2 * i] = first[i];
    if (2 * i + 1 < size) out[2 * i + 1] = second[i];
  }
}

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

struct Decompressor {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// One chunk's pixels: `rows` lines of `width` pixels from (x0, y0) of the data window.
struct ChunkBox {
  std::int64_t x0 = 0, y0 = 0, width = 0, rows = 0;
};

class ChunkDecoder {
 public:
  ChunkDecoder(const ExrHeader& h, std::size_t channel, double threshold, const ByteSource& source, BitMask& mask)
      : h_(h), reader_(source), mask_(mask), test_(exrSampleTest(h.channels[channel].type == 1, threshold)) {
    for (std::size_t c = 0; c < channel; ++c) channel_bytes_before_ += h.channels[c].bytes;
    for (const ExrChannel& c : h.channels) pixel_bytes_ += c.bytes;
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
    for (std::size_t i = 0; i < offsets_.size(); ++i) offsets_[i] = readUint64(table + 8 * i);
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
    if (h_.tiled ? readInt32(head) != tile_x || readInt32(head + 4) != tile_y || readInt32(head + 8) != 0 ||
                       readInt32(head + 12) != 0
                 : readInt32(head) != box.y0)
      return false;
    const std::int32_t packed_bytes = readInt32(head + head_bytes - 4);
    const auto raw_bytes = static_cast<std::size_t>(box.rows * box.width * pixel_bytes_);
    if (packed_bytes <= 0 || static_cast<std::size_t>(packed_bytes) > raw_bytes) return false;
    const unsigned char* packed =
        reader_.read(static_cast<std::int64_t>(offset + head_bytes), static_cast<std::size_t>(packed_bytes));
    if (!packed) return false;
    const unsigned char* raw = packed;
    // A chunk that would not shrink is stored as it is, whatever the compression.
    if (static_cast<std::size_t>(packed_bytes) < raw_bytes) {
      if (h_.compression == kNone) return false;
      if (!inflate(packed, static_cast<std::size_t>(packed_bytes), raw_bytes)) return false;
      raw = raw_.data();
    }
    const int sample_bytes = test_.half ? 2 : 4;
    const std::int64_t line_bytes = box.width * pixel_bytes_;
    const std::int64_t x_lo = std::max(box.x0, h_.display.x0), x_hi = std::min(box.x0 + box.width - 1, h_.display.x1);
    if (x_lo > x_hi) return true;
    for (std::int64_t r = 0; r < box.rows; ++r) {
      const std::int64_t y = box.y0 + r;
      if (y < h_.display.y0 || y > h_.display.y1) continue;
      const unsigned char* line = raw + r * line_bytes + channel_bytes_before_ * box.width;
      testExrSamples(test_, line + (x_lo - box.x0) * sample_bytes, x_hi - x_lo + 1,
              mask_.row(static_cast<int>(y - h_.display.y0)), x_lo - h_.display.x0);
    }
    return true;
  }

  bool inflate(const unsigned char* packed, std::size_t packed_bytes, std::size_t raw_bytes) {
    if (!decompressor_) decompressor_.reset(libdeflate_alloc_decompressor());
    if (!decompressor_) return false;
    scratch_.resize(raw_bytes);
    raw_.resize(raw_bytes);
    if (libdeflate_zlib_decompress(decompressor_.get(), packed, packed_bytes, scratch_.data(), raw_bytes, nullptr) !=
        LIBDEFLATE_SUCCESS)
      return false;
    unpredict(scratch_.data(), raw_bytes);
    interleave(scratch_.data(), raw_bytes, raw_.data());
    return true;
  }

  const ExrHeader& h_;
  ChunkReader reader_;
  BitMask& mask_;
  ExrSampleTest test_;
  std::int64_t channel_bytes_before_ = 0, pixel_bytes_ = 0;
  std::vector<std::uint64_t> offsets_;
  std::unique_ptr<libdeflate_decompressor, Decompressor> decompressor_;
  std::vector<unsigned char> scratch_, raw_;
};

}  // namespace

bool exrSamplesTestable(const ExrHeader& h, std::size_t channel, double threshold) {
  if (std::endian::native != std::endian::little) return false;  // the samples are read as stored
  if (channel >= h.channels.size() || !(threshold > 0.0) || !std::isfinite(threshold)) return false;
  return h.channels[channel].type == 1 || h.channels[channel].type == 2;
}

bool exrChunksFit(const ExrHeader& h, std::size_t channel, double threshold) {
  const bool compression = h.compression == kNone || h.compression == kZips || h.compression == kZip;
  return exrSamplesTestable(h, channel, threshold) && compression && (!h.tiled || h.level_mode == 0);
}

bool decodeExrChunks(const ExrHeader& h, std::size_t channel, double threshold, const ByteSource& source,
                     BitMask& mask) {
  return ChunkDecoder(h, channel, threshold, source, mask).run();
}

}  // namespace tutrace::detail
