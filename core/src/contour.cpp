// Stage 1 (paper section 4): crack-following boundary trace on pixel corners, crack
// midpoints, and the constrained QEM decimation into the dense contour.
#include "tutrace/contour.h"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "qem_decimation.h"

namespace tutrace {

namespace {

// Directions in y-down image coordinates: 0 = +x, 1 = +y, 2 = -x, 3 = -y. Turning
// right (clockwise on screen) is +1, turning left is +3.
constexpr std::array<int, 4> kDx{1, 0, -1, 0};
constexpr std::array<int, 4> kDy{0, 1, 0, -1};

// Index of the pixel whose centre is at corner + 0.5 * offset, offset components in {-1, +1}.
int pixelIndex(int corner, int offset) { return offset > 0 ? corner : corner - 1; }

}  // namespace

Polygon traceBoundaryCorners(const BitMask& mask) {
  Polygon corners;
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
  if (start_y < 0 || !mask.get(start_x, start_y)) return corners;

  // Invariant: we move along a crack with foreground on the right and background on the
  // left (on screen), which makes the shoelace area positive in y-down coordinates.
  int x = start_x, y = start_y, dir = 0;
  const long long max_steps = 4LL * (mask.width() + 1LL) * (mask.height() + 1LL) + 4;
  for (long long step = 0; step < max_steps; ++step) {
    corners.push_back({static_cast<double>(x), static_cast<double>(y)});
    x += kDx[dir];
    y += kDy[dir];
    // The two pixels ahead of the new corner, left and right of the direction of travel.
    const int rx = -kDy[dir], ry = kDx[dir];  // "right" of dir in y-down coordinates
    const bool ahead_right = mask.get(pixelIndex(x, kDx[dir] + rx), pixelIndex(y, kDy[dir] + ry));
    const bool ahead_left = mask.get(pixelIndex(x, kDx[dir] - rx), pixelIndex(y, kDy[dir] - ry));
    if (ahead_left) {
      // Both ahead pixels foreground: the boundary turns left. Left foreground only is a
      // saddle (the pixel behind-right touches ahead-left by a corner): turning left too
      // keeps that 8-connected foreground together.
      dir = (dir + 3) & 3;
    } else if (!ahead_right) {
      dir = (dir + 1) & 3;
    }
    // A saddle corner is visited twice with different directions, so the stop test is
    // on the (corner, direction) pair, not on the point alone.
    if (x == start_x && y == start_y && dir == 0) break;
  }
  return corners;
}

Polygon crackMidpoints(const Polygon& corners) {
  Polygon midpoints;
  const std::size_t n = corners.size();
  midpoints.reserve(n);
  for (std::size_t i = 0; i < n; ++i) midpoints.push_back(lerp(corners[i], corners[(i + 1) % n], 0.5));
  return midpoints;
}

DenseContour extractDenseContour(const BitMask& cleaned, const ContourParams& params) {
  DenseContour result;
  result.corners = traceBoundaryCorners(cleaned);
  result.boundary = crackMidpoints(result.corners);
  // The midpoint edges are 1 or 0.71 px long: with d_max below that nothing collapses
  // and the boundary itself is returned (the only case where an edge exceeds d_max).
  result.vertices = decimateBoundaryQem(result.boundary, params.d_max, params.err_max);
  return result;
}

}  // namespace tutrace
