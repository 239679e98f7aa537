#include "input/exr_zip.h"

#include <libdeflate.h>

#include <cstdint>

#include "support/simd.h"

namespace tutrace::detail {
namespace {

// libdeflate's fast loop may write this far past the data it has produced; with the room
// it runs to the end of small chunks (tiles) too, instead of its byte-by-byte tail.
constexpr std::size_t kInflateSlack = 320;
constexpr std::size_t kPaddedInputBytes = 4096;

#if TUTRACE_SSE2
// Running byte sums within the 16 lanes of `v`, plus `carry` (its byte in every lane).
__m128i prefixSum(__m128i v, __m128i carry) {
  v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
  v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
  v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
  v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
  return _mm_add_epi8(v, carry);
}

// Lane 15 of `v` in every lane, in registers: reading it back from memory right after
// the store would stall each block on the store.
__m128i lastLane(__m128i v) {
  return _mm_shuffle_epi32(_mm_shufflehi_epi16(_mm_unpackhi_epi8(v, v), 0xff), 0xff);
}
#endif

// The byte sum of t[0, n), modulo 256.
unsigned char byteSum(const unsigned char* t, std::size_t n) {
  std::size_t i = 0;
  std::uint64_t sum = 0;
#if TUTRACE_SSE2
  __m128i acc = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16)
    acc = _mm_add_epi64(acc, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(t + i)), _mm_setzero_si128()));
  sum = static_cast<std::uint64_t>(_mm_cvtsi128_si64(acc)) +
        static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(acc, acc)));
#endif
  for (; i < n; ++i) sum += t[i];
  return static_cast<unsigned char>(sum);
}

}  // namespace

// OpenEXR's ZIP filter stores each byte as its difference to the previous one plus 128,
// with the low bytes of the samples first and the high ones after them. Undone at once:
// the running sum of the first half starts from 128, that of the second from the first
// half's last value, so both halves are summed side by side and interleaved as they go.
void unpredictInterleaved(const unsigned char* t, std::size_t size, unsigned char* out) {
  const std::size_t first_size = (size + 1) / 2, second_size = size - first_size;
  const unsigned char* second = t + first_size;
  auto last_a = static_cast<unsigned char>(128);
  auto last_b = static_cast<unsigned char>(128 + byteSum(t, first_size) - 128 * first_size);
  std::size_t i = 0;
#if TUTRACE_SSE2
  const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
  __m128i carry_a = _mm_set1_epi8(static_cast<char>(last_a)), carry_b = _mm_set1_epi8(static_cast<char>(last_b));
  for (; i + 16 <= second_size; i += 16) {
    const __m128i a = prefixSum(_mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(t + i)), bias), carry_a);
    const __m128i b = prefixSum(_mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(second + i)), bias), carry_b);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i), _mm_unpacklo_epi8(a, b));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i + 16), _mm_unpackhi_epi8(a, b));
    carry_a = lastLane(a);
    carry_b = lastLane(b);
  }
  last_a = static_cast<unsigned char>(_mm_cvtsi128_si32(carry_a));
  last_b = static_cast<unsigned char>(_mm_cvtsi128_si32(carry_b));
#endif
  for (; i < first_size; ++i) {
    out[2 * i] = last_a = static_cast<unsigned char>(last_a + t[i] - 128);
    if (i < second_size) out[2 * i + 1] = last_b = static_cast<unsigned char>(last_b + second[i] - 128);
  }
}

void ZipChunkInflater::FreeDecompressor::operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }

const unsigned char* ZipChunkInflater::inflate(const unsigned char* packed, std::size_t packed_bytes,
                                               std::size_t raw_bytes) {
  const unsigned char* inflated = inflateOnly(packed, packed_bytes, raw_bytes);
  if (!inflated) return nullptr;
  if (raw_.size() < raw_bytes) raw_.resize(raw_bytes);
  unpredictInterleaved(inflated, raw_bytes, raw_.data());
  return raw_.data();
}

const unsigned char* ZipChunkInflater::inflateOnly(const unsigned char* packed, std::size_t packed_bytes,
                                                   std::size_t raw_bytes) {
  if (!decompressor_) decompressor_.reset(libdeflate_alloc_decompressor());
  if (!decompressor_) return nullptr;
  if (scratch_.size() < raw_bytes + kInflateSlack) scratch_.resize(raw_bytes + kInflateSlack);
  // The same for the input: a short stream is copied with room after it, and must
  // still end within its own bytes.
  const unsigned char* in = packed;
  std::size_t in_bytes = packed_bytes;
  if (packed_bytes < kPaddedInputBytes) {
    padded_.assign(packed, packed + packed_bytes);
    padded_.resize(packed_bytes + kInflateSlack);
    in = padded_.data();
    in_bytes = padded_.size();
  }
  std::size_t inflated = 0, read = 0;
  if (libdeflate_zlib_decompress_ex(decompressor_.get(), in, in_bytes, scratch_.data(), raw_bytes + kInflateSlack, &read,
                                    &inflated) != LIBDEFLATE_SUCCESS ||
      read > packed_bytes || inflated != raw_bytes)
    return nullptr;
  return scratch_.data();
}

}  // namespace tutrace::detail
