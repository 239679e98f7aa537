#include "input/exr_piz.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "input/image_bytes.h"

namespace tutrace::detail {
namespace {

constexpr std::uint32_t kBitmapBytes = (1u << 16) / 8;
constexpr std::uint32_t kMaxRank14 = 1u << 14;  // ranks below it: the 14-bit transform


// One inverse Haar step, (low, high) -> (a, b). The 14-bit one works on signed 16-bit
// values, the 16-bit one modulo 1 << 16; both keep every value 16 bits as OpenEXR does.
struct Haar14 {
  static void step(std::uint16_t low, std::uint16_t high, std::uint16_t& a, std::uint16_t& b) {
    const int h = static_cast<std::int16_t>(high);
    const int sum = static_cast<std::int16_t>(low) + (h & 1) + (h >> 1);
    a = static_cast<std::uint16_t>(sum);
    b = static_cast<std::uint16_t>(sum - h);
  }
};

struct Haar16 {
  static void step(std::uint16_t low, std::uint16_t high, std::uint16_t& a, std::uint16_t& b) {
    const int m = low, d = high;
    const int bb = (m - (d >> 1)) & 0xffff;
    b = static_cast<std::uint16_t>(bb);
    a = static_cast<std::uint16_t>((d + bb - 0x8000) & 0xffff);
  }
};

// One inverse step on each of the W words of two samples.
template <typename Step, int W>
void steps(std::uint16_t* p, std::uint16_t* q) {
  for (int j = 0; j < W; ++j) Step::step(p[j], q[j], p[j], q[j]);
}

// A 2 x 2 block restored, each of its samples' W words, in registers.
template <typename Step, int W>
void block(std::uint16_t* q00, std::uint16_t* q01, std::uint16_t* q10, std::uint16_t* q11) {
  for (int j = 0; j < W; ++j) {
    std::uint16_t i00, i01, i10, i11;
    Step::step(q00[j], q10[j], i00, i10);
    Step::step(q01[j], q11[j], i01, i11);
    Step::step(i00, i01, q00[j], q01[j]);
    Step::step(i10, i11, q10[j], q11[j]);
  }
}

// The 2D transform undone in place on an nx x ny grid of samples of W words each (each
// word its own transform), rows one after the other: from the coarsest level down, each
// 2 x 2 block of the level (a column or row left over at an odd size: each pair) is
// restored from its average and differences. The words of a sample are undone together.
template <typename Step, int W>
void unwavelet(std::uint16_t* in, std::int64_t nx, std::int64_t ny) {
  const std::int64_t n = std::min(nx, ny), oy = nx * W;
  std::int64_t p = 1;
  while (p <= n) p <<= 1;
  std::int64_t p2 = p >> 1;
  for (p = p2 >> 1; p >= 1; p2 = p, p >>= 1) {
    const std::int64_t ox1 = W * p, oy1 = oy * p;
    std::int64_t y = 0;
    for (; y + p2 <= ny; y += p2) {
      std::uint16_t* row = in + y * oy;
      std::int64_t x = 0;
      for (; x + p2 <= nx; x += p2) {
        std::uint16_t* const q00 = row + x * W;
        std::uint16_t* const q01 = q00 + ox1;
        std::uint16_t* const q10 = q00 + oy1;
        std::uint16_t* const q11 = q10 + ox1;
        block<Step, W>(q00, q01, q10, q11);
      }
      if (nx & p) steps<Step, W>(row + x * W, row + x * W + oy1);
    }
    if (ny & p) {
      std::uint16_t* const row = in + y * oy;
      for (std::int64_t x = 0; x + p2 <= nx; x += p2) steps<Step, W>(row + x * W, row + x * W + ox1);
    }
  }
}

template <int W>
void unwaveletWords(std::uint16_t* in, std::int64_t nx, std::int64_t ny, bool fourteen_bit) {
  if (fourteen_bit)
    unwavelet<Haar14, W>(in, nx, ny);
  else
    unwavelet<Haar16, W>(in, nx, ny);
}

}  // namespace

bool PizChunkDecoder::readBitmap(const unsigned char* packed, std::size_t packed_bytes, std::size_t& at) {
  if (packed_bytes < 4) return false;
  const std::uint32_t first = littleEndian16(packed), last = littleEndian16(packed + 2);
  at = 4;
  if (last >= kBitmapBytes) return false;
  const unsigned char* const bitmap = packed + at;  // bytes first..last of the whole bitmap
  if (first <= last) {
    if (last - first + 1 > packed_bytes - at) return false;
    at += last - first + 1;
  }
  // Every word has an entry, so the lookup needs no bound: ranks past the last one (only
  // in a corrupt chunk) stand for 0, as in OpenEXR.
  values_.resize(std::size_t{1} << 16);
  values_[0] = 0;  // 0 always occurs
  std::uint32_t rank = 1;
  for (std::uint32_t i = first; i <= last; ++i)
    for (unsigned bits = bitmap[i - first] & (i == 0 ? 0xfeu : 0xffu); bits != 0; bits &= bits - 1)
      values_[rank++] = static_cast<std::uint16_t>(i * 8 + static_cast<std::uint32_t>(std::countr_zero(bits)));
  std::fill(values_.begin() + rank, values_.begin() + std::max(rank, filled_), std::uint16_t{0});
  filled_ = rank;
  max_rank_ = rank - 1;
  return true;
}

const unsigned char* PizChunkDecoder::decode(const unsigned char* packed, std::size_t packed_bytes,
                                             std::int64_t width, std::int64_t rows, const PizChannel& channel) {
  if (std::endian::native != std::endian::little) return nullptr;  // the words are handed out as stored
  std::size_t at = 0;
  if (!readBitmap(packed, packed_bytes, at) || packed_bytes - at < 4) return nullptr;
  std::uint32_t stream_bytes = 0;
  for (int i = 3; i >= 0; --i) stream_bytes = stream_bytes << 8 | packed[at + static_cast<std::size_t>(i)];
  at += 4;
  // OpenEXR writes nothing after the stream.
  if (stream_bytes != packed_bytes - at) return nullptr;
  const auto pixels = static_cast<std::size_t>(width * rows);
  // A value costs at least a bit of the stream, a run of up to 255 values 9: a chunk that
  // claims far more than its stream can hold is refused before its buffer is allocated.
  const std::size_t count = pixels * static_cast<std::size_t>(channel.pixel_words);
  if (count / 32 > std::size_t{stream_bytes} * 8) return nullptr;
  words_.resize(count);
  if (!huffman_.decode(packed + at, stream_bytes, words_.data(), words_.size())) return nullptr;
  std::uint16_t* const mine = words_.data() + pixels * static_cast<std::size_t>(channel.words_before);
  if (channel.words == 2)
    unwaveletWords<2>(mine, width, rows, max_rank_ < kMaxRank14);
  else
    unwaveletWords<1>(mine, width, rows, max_rank_ < kMaxRank14);
  const std::uint16_t* const values = values_.data();
  const std::size_t mine_count = pixels * static_cast<std::size_t>(channel.words);
  for (std::size_t i = 0; i < mine_count; ++i) mine[i] = values[mine[i]];
  return reinterpret_cast<const unsigned char*>(mine);
}

}  // namespace tutrace::detail
