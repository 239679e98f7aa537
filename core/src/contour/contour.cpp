// Stage 1 (paper section 4): crack-following boundary trace on pixel corners, crack
// midpoints, and the constrained QEM decimation into the dense contour.
#include "tutrace/contour.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

#include "contour/qem_decimation.h"
#include "support/simd.h"

namespace tutrace {

namespace {

// Directions in y-down image coordinates: 0 = +x, 1 = +y, 2 = -x, 3 = -y. Turning
// right (clockwise on screen) is +1, turning left is +3.
constexpr Vec2 kStep[4] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};

// The 2x2 pixels around corner (x, y) as a 4-bit code: bit 0 = (x-1, y-1), bit 1 =
// (x, y-1), bit 2 = (x-1, y), bit 3 = (x, y).
constexpr int kTopLeft = 1, kTopRight = 2, kBottomLeft = 4, kBottomRight = 8;

// kTurn[dir][code]: the direction leaving a corner entered going `dir`, given its 2x2
// code. We move along a crack with foreground on the right and background on the left
// (on screen), which makes the shoelace area positive in y-down coordinates. Of the two
// pixels ahead: left foreground turns left (both foreground: the boundary turns; left
// only is a saddle, where the pixel behind-right touches ahead-left by a corner, and
// turning left keeps that 8-connected foreground together); else right background
// turns right; else straight on.
constexpr std::array<std::array<std::uint8_t, 16>, 4> kTurn = [] {
  // Ahead-left and ahead-right pixels per direction (right of dir is (-dy, dx)).
  constexpr int left[4] = {kTopRight, kBottomRight, kBottomLeft, kTopLeft};
  constexpr int right[4] = {kBottomRight, kBottomLeft, kTopLeft, kTopRight};
  std::array<std::array<std::uint8_t, 16>, 4> turn{};
  for (int dir = 0; dir < 4; ++dir)
    for (int code = 0; code < 16; ++code)
      turn[dir][code] = static_cast<std::uint8_t>((code & left[dir]) ? (dir + 3) & 3 : (code & right[dir]) ? dir : (dir + 1) & 3);
  return turn;
}();

// The mask with a zero word on each side of every row and a zero row above and below:
// the walk reads the 2x2 pixels of any corner (x in [0, W], y in [0, H]) without
// bounds checks. Pixel (x, y) is bit x + 64 of padded row y + 1.
class PaddedBits {
 public:
  // Every word written once (no zero fill first: the copy is most of the cost of a
  // short trace).
  explicit PaddedBits(const BitMask& mask)
      : stride_(static_cast<std::size_t>(mask.wordsPerRow()) + 2),
        words_(std::make_unique_for_overwrite<std::uint64_t[]>(stride_ * (static_cast<std::size_t>(mask.height()) + 2))) {
    const std::size_t height = static_cast<std::size_t>(mask.height());
    std::fill_n(words_.get(), stride_, 0);
    for (std::size_t y = 0; y < height; ++y) {
      std::uint64_t* row = words_.get() + (y + 1) * stride_;
      row[0] = 0;
      std::copy_n(mask.row(static_cast<int>(y)), stride_ - 2, row + 1);
      row[stride_ - 1] = 0;
    }
    std::fill_n(words_.get() + (height + 1) * stride_, stride_, 0);
  }
  // A corner as one number: the bit index, in the padded words read as one bit stream,
  // of its top-left pixel (x - 1, y - 1). A step moves it by +-1 or +-rowBits().
  std::size_t cornerBit(int x, int y) const {
    return static_cast<std::size_t>(y) * rowBits() + static_cast<std::size_t>(x) + 63;
  }
  std::size_t rowBits() const { return 64 * stride_; }
  // The 2x2 code of the corner at `bit`.
  int code(std::size_t bit) const { return pair(bit) | pair(bit + rowBits()) << 2; }

 private:
  // Bits `bit` and `bit + 1` of the stream (pixels x - 1 and x of a padded row) as bits
  // 0 and 1. Little-endian: the 8 bytes from byte bit / 8 hold both, whatever the word
  // boundaries (the right padding word keeps the read inside the array).
  int pair(std::size_t bit) const {
    if constexpr (std::endian::native == std::endian::little && detail::kMachineFastPaths) {
      std::uint64_t bytes;
      std::memcpy(&bytes, reinterpret_cast<const unsigned char*>(words_.get()) + (bit >> 3), sizeof bytes);
      return static_cast<int>((bytes >> (bit & 7)) & 3);
    } else {
      const std::uint64_t* word = words_.get() + (bit >> 6);
      const unsigned shift = bit & 63;
      if (shift < 63) return static_cast<int>((*word >> shift) & 3);
      return static_cast<int>((*word >> 63) | (word[1] & 1) << 1);  // the pair straddles two words
    }
  }
  std::size_t stride_;
  std::unique_ptr<std::uint64_t[]> words_;
};

// Walks the closed boundary that runs along the top side of foreground pixel
// (start_x, start_y) going +x (the pixel above it is background), calling emit(corner,
// dir) for every crack (from that corner, going dir) in order.
template <class Emit>
void walkLoop(const PaddedBits& bits, int start_x, int start_y, long long max_steps, Emit emit) {
  // The corner twice: as exact doubles for emit, and as its bit in `bits`.
  const std::size_t row_bits = bits.rowBits();
  const std::size_t step_bits[4] = {1, row_bits, ~std::size_t{0}, ~row_bits + 1};  // +-1, +-row (mod 2^64)
  Vec2 corner{static_cast<double>(start_x), static_cast<double>(start_y)};
  const std::size_t start = bits.cornerBit(start_x, start_y);
  std::size_t at = start;
  int dir = 0;
  for (long long step = 0; step < max_steps; ++step) {
    emit(corner, dir);
    corner = corner + kStep[dir];
    at += step_bits[dir];
    dir = kTurn[dir][bits.code(at)];
    // A saddle corner is visited twice with different directions, so the stop test is
    // on the (corner, direction) pair, not on the point alone.
    if (at == start && dir == 0) break;
  }
}

// More steps than any boundary of the mask has cracks.
long long maxLoopSteps(const BitMask& mask) { return 4LL * (mask.width() + 1LL) * (mask.height() + 1LL) + 4; }

// Walks the outer boundary of the mask's foreground on pixel corners, calling
// emit(corner, dir) for every crack (from that corner, going dir) in order.
template <class Emit>
void walkBoundary(const BitMask& mask, Emit emit) {
  // First foreground pixel in raster order: top-most row, then left-most. Its top-left
  // corner is on the outer boundary with the crack along its top side going +x, so
  // the trace follows the component containing that pixel (documented choice when a
  // mask has several components) and ignores holes (they have their own boundaries).
  int start_x = -1, start_y = -1;
  const std::vector<std::uint64_t>& words = mask.words();
  // 64 pixels a word, 256 a test (most frames start many rows down); bit k of a row's
  // word w is x = 64 w + k.
  std::size_t i = 0;
  while (i + 4 <= words.size() && (words[i] | words[i + 1] | words[i + 2] | words[i + 3]) == 0) i += 4;
  for (; i < words.size(); ++i)
    if (words[i] != 0) {
      const std::size_t per_row = static_cast<std::size_t>(mask.wordsPerRow());
      start_y = static_cast<int>(i / per_row);
      start_x = static_cast<int>((i % per_row) * 64 + static_cast<std::size_t>(std::countr_zero(words[i])));
      break;
    }
  if (start_y < 0 || !mask.get(start_x, start_y)) return;
  walkLoop(PaddedBits(mask), start_x, start_y, maxLoopSteps(mask), emit);
}

// Half a crack per direction: x + 0.5 dx is exact, the same value crackMidpoints
// computes from the two corners.
constexpr Vec2 kHalfStep[4] = {{0.5, 0.0}, {0.0, 0.5}, {-0.5, 0.0}, {0.0, -0.5}};

}  // namespace

Polygon traceBoundaryCorners(const BitMask& mask) {
  Polygon corners;
  walkBoundary(mask, [&](Vec2 corner, int) { corners.push_back(corner); });
  return corners;
}

Polygon crackMidpoints(const Polygon& corners) {
  Polygon midpoints;
  const std::size_t n = corners.size();
  midpoints.reserve(n);
  for (std::size_t i = 0; i < n; ++i) midpoints.push_back(lerp(corners[i], corners[(i + 1) % n], 0.5));
  return midpoints;
}

Polygon traceBoundaryMidpoints(const BitMask& mask) {
  // The length is unknown until the walk ends: collect into a per-thread buffer that
  // keeps its size from frame to frame (written through a pointer, grown by doubling),
  // then copy once at the exact size.
  thread_local Polygon buffer(1024);
  Vec2* out = buffer.data();
  Vec2* end = out + buffer.size();
  walkBoundary(mask, [&](Vec2 corner, int dir) {
    if (out == end) {
      const std::size_t count = buffer.size();
      buffer.resize(2 * count);
      out = buffer.data() + count;
      end = buffer.data() + buffer.size();
    }
    *out++ = corner + kHalfStep[dir];
  });
  return Polygon(buffer.data(), out);
}

std::vector<Polygon> traceAllBoundaryMidpoints(const BitMask& mask) {
  std::vector<Polygon> loops;
  if (mask.empty()) return loops;
  const PaddedBits bits(mask);
  const long long max_steps = maxLoopSteps(mask);
  // Every closed boundary has a crack with foreground below and background above,
  // walked going +x: a loop starts at each such crack no loop has walked yet.
  BitMask walked(mask.width(), mask.height());  // pixels whose top crack a loop walked
  for (int y = 0; y < mask.height(); ++y) {
    const std::uint64_t* row = mask.row(y);
    const std::uint64_t* above = y > 0 ? mask.row(y - 1) : nullptr;
    for (int w = 0; w < mask.wordsPerRow(); ++w) {
      std::uint64_t tops = row[w] & ~(above ? above[w] : 0);
      for (; tops != 0; tops &= tops - 1) {
        const int bit = std::countr_zero(tops);
        if ((walked.row(y)[w] >> bit) & 1) continue;
        Polygon loop;
        walkLoop(bits, 64 * w + bit, y, max_steps, [&](Vec2 corner, int dir) {
          if (dir == 0) walked.set(static_cast<int>(corner.x), static_cast<int>(corner.y));
          loop.push_back(corner + kHalfStep[dir]);
        });
        loops.push_back(std::move(loop));
      }
    }
  }
  return loops;
}

DenseContour extractDenseContour(const BitMask& cleaned, const ContourParams& params) {
  DenseContour result;
  result.boundary = traceBoundaryMidpoints(cleaned);
  // The midpoint edges are 1 or 0.71 px long: with d_max below that nothing collapses
  // and the boundary itself is returned (the only case where an edge exceeds d_max).
  result.vertices = decimateBoundaryQem(result.boundary, params.d_max, params.err_max);
  return result;
}

}  // namespace tutrace
