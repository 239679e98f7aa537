// Stage 1 (paper section 4): crack-following boundary trace on pixel corners, crack
// midpoints, and the constrained QEM decimation into the dense contour.
#include "tutrace/contour.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "qem_decimation.h"

namespace tutrace {

namespace {

// Directions in y-down image coordinates: 0 = +x, 1 = +y, 2 = -x, 3 = -y. Turning
// right (clockwise on screen) is +1, turning left is +3.
constexpr std::array<int, 4> kDx{1, 0, -1, 0};
constexpr std::array<int, 4> kDy{0, 1, 0, -1};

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
  // The 2x2 code of corner (x, y).
  int code(int x, int y) const {
    const std::uint64_t* above = words_.get() + static_cast<std::size_t>(y) * stride_;
    return pair(above, x) | pair(above + stride_, x) << 2;
  }

 private:
  // Pixels x - 1 and x of a padded row as bits 0 and 1.
  static int pair(const std::uint64_t* row, int x) {
    const unsigned bit = static_cast<unsigned>(x) + 63;  // position of pixel x - 1
    const std::uint64_t* word = row + (bit >> 6);
    const unsigned shift = bit & 63;
    if (shift < 63) return static_cast<int>((*word >> shift) & 3);
    return static_cast<int>((*word >> 63) | (word[1] & 1) << 1);  // the pair straddles two words
  }
  std::size_t stride_;
  std::unique_ptr<std::uint64_t[]> words_;
};

// Walks the outer boundary of the mask's foreground on pixel corners, calling
// emit(x, y, dir) for every crack (from corner (x, y), going dir) in order.
template <class Emit>
void walkBoundary(const BitMask& mask, Emit emit) {
  // First foreground pixel in raster order: top-most row, then left-most. Its top-left
  // corner is on the outer boundary with the crack along its top side going +x, so
  // the trace follows the component containing that pixel (documented choice when a
  // mask has several components) and ignores holes (they have their own boundaries).
  int start_x = -1, start_y = -1;
  const std::vector<std::uint64_t>& words = mask.words();
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i] != 0) {  // scan 64 pixels at a time; bit k of a row's word w is x = 64 w + k
      const std::size_t per_row = static_cast<std::size_t>(mask.wordsPerRow());
      start_y = static_cast<int>(i / per_row);
      start_x = static_cast<int>((i % per_row) * 64 + static_cast<std::size_t>(std::countr_zero(words[i])));
      break;
    }
  if (start_y < 0 || !mask.get(start_x, start_y)) return;

  const PaddedBits bits(mask);
  int x = start_x, y = start_y, dir = 0;
  const long long max_steps = 4LL * (mask.width() + 1LL) * (mask.height() + 1LL) + 4;
  for (long long step = 0; step < max_steps; ++step) {
    emit(x, y, dir);
    x += kDx[dir];
    y += kDy[dir];
    dir = kTurn[dir][bits.code(x, y)];
    // A saddle corner is visited twice with different directions, so the stop test is
    // on the (corner, direction) pair, not on the point alone.
    if (x == start_x && y == start_y && dir == 0) break;
  }
}

}  // namespace

Polygon traceBoundaryCorners(const BitMask& mask) {
  Polygon corners;
  walkBoundary(mask, [&](int x, int y, int) { corners.push_back({static_cast<double>(x), static_cast<double>(y)}); });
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
  // Half a crack per direction: x + 0.5 dx is exact, the same value crackMidpoints
  // computes from the two corners.
  static constexpr Vec2 kHalfStep[4] = {{0.5, 0.0}, {0.0, 0.5}, {-0.5, 0.0}, {0.0, -0.5}};
  Polygon midpoints;
  walkBoundary(mask, [&](int x, int y, int dir) {
    midpoints.push_back(Vec2{static_cast<double>(x), static_cast<double>(y)} + kHalfStep[dir]);
  });
  return midpoints;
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
