#include "tutrace/refit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "support/parallel.h"
#include "support/boundary_path.h"
#include "support/segment_grid.h"

namespace tutrace {

namespace {

struct Line {
  Vec2 point;      // a point on the line (the span's centroid)
  Vec2 direction;  // unit
  bool valid = false;
};

// Total least-squares line through boundary points first..last (circular, inclusive;
// both are boundary indices, in [0, size)).
Line fitSpan(const Polygon& boundary, int first, int last) {
  const int n = static_cast<int>(boundary.size());
  const int count = ((last - first) % n + n) % n + 1;
  Line line;
  // An edge stands for a short stretch of boundary; a span over half the boundary means
  // the anchors came out of order (a vertex nearer another part of a thin feature).
  if (count < 2 || count > n / 2) return line;
  // The span in at most two straight pieces (no modulo per point), summed in the same order.
  const int head = std::min(count, n - first);
  Vec2 mean{0, 0};
  for (int k = first; k < first + head; ++k) mean = mean + boundary[k];
  for (int k = 0; k < count - head; ++k) mean = mean + boundary[k];
  mean = (1.0 / count) * mean;
  double sxx = 0, sxy = 0, syy = 0;
  auto scatter = [&](Vec2 p) {
    const Vec2 d = p - mean;
    sxx += d.x * d.x; sxy += d.x * d.y; syy += d.y * d.y;
  };
  for (int k = first; k < first + head; ++k) scatter(boundary[k]);
  for (int k = 0; k < count - head; ++k) scatter(boundary[k]);
  // Principal direction of the 2x2 scatter matrix.
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  line.point = mean;
  line.direction = {std::cos(angle), std::sin(angle)};
  line.valid = sxx + syy > 0;
  return line;
}

// Intersection of two lines, or false when nearly parallel.
bool intersect(const Line& a, const Line& b, Vec2* r_point) {
  const double denom = cross(a.direction, b.direction);
  if (std::abs(denom) < 0.05) return false;  // under ~3 degrees apart: the corner is ill-defined
  const double t = cross(b.point - a.point, b.direction) / denom;
  *r_point = a.point + t * a.direction;
  return true;
}

Vec2 projectOnto(const Line& line, Vec2 p) { return line.point + dot(p - line.point, line.direction) * line.direction; }

Polygon refitFrame(const Polygon& shape, const Polygon& boundary, const detail::SegmentGrid& grid, double max_shift) {
  const int m = static_cast<int>(shape.size());
  if (m < 3 || boundary.size() < 3) return shape;
  // Runs of coincident vertices act as one vertex.
  std::vector<int> run_start;  // first vertex of each run
  for (int v = 0; v < m; ++v)
    if (!(shape[v] == shape[(v + m - 1) % m])) run_start.push_back(v);
  const int runs = static_cast<int>(run_start.size());
  if (runs < 3) return shape;
  std::vector<int> anchor(runs);
  for (int r = 0; r < runs; ++r) anchor[r] = detail::nearestBoundaryIndex(grid, boundary, shape[run_start[r]]);
  // Edge r joins run r to run r+1 and stands for the boundary between their anchors.
  std::vector<Line> lines(runs);
  for (int r = 0; r < runs; ++r) lines[r] = fitSpan(boundary, anchor[r], anchor[(r + 1) % runs]);
  Polygon result = shape;
  for (int r = 0; r < runs; ++r) {
    const Vec2 original = shape[run_start[r]];
    const Line& before = lines[(r + runs - 1) % runs];
    const Line& after = lines[r];
    Vec2 moved = original;
    if (before.valid && after.valid && intersect(before, after, &moved)) {
    } else if (before.valid && after.valid) {
      moved = 0.5 * (projectOnto(before, original) + projectOnto(after, original));
    } else if (before.valid) {
      moved = projectOnto(before, original);
    } else if (after.valid) {
      moved = projectOnto(after, original);
    }
    const Vec2 shift = moved - original;
    const double length = norm(shift);
    if (length > max_shift) moved = original + (max_shift / length) * shift;
    const int end = r + 1 < runs ? run_start[r + 1] : run_start[0] + m;
    for (int v = run_start[r]; v < end; ++v) result[v % m] = moved;
  }
  return result;
}

}  // namespace

RefitResult refitToBoundary(const AnimatedPolygon& polygon, const FrameBoundaries& boundaries,
                            const RefitParams& params, const Progress& progress) {
  RefitResult result;
  result.polygon = polygon;
  if (!params.enabled) return result;
  if (boundaries.frameCount() != polygon.frame_count)
    throw std::logic_error("refitToBoundary: one boundary per frame is needed");
  std::vector<char> reverted(polygon.frame_count, 0);
  detail::parallelFor(polygon.frame_count, [&](int f) {
    if (progress.cancelled()) throw Cancelled{};
    const Polygon input = polygon.frame(f);
    const Polygon fitted = refitFrame(input, boundaries[f], boundaries.index().grids[f], params.max_shift);
    if (!isSimple(fitted)) { reverted[f] = 1; return; }
    for (int v = 0; v < polygon.vertex_count; ++v) result.polygon.at(v, f) = fitted[v];
  });
  result.frames_reverted = static_cast<int>(std::count(reverted.begin(), reverted.end(), 1));
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
