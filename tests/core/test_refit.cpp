// Vertex re-placement (refit.h) against the computation written out plainly: each
// vertex anchored at its nearest boundary point, a total-least-squares line through the
// boundary between consecutive anchors, each vertex at the intersection of its two
// lines, moved at most max_shift; coincident vertices as one; a frame whose result
// would cross itself left as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tutrace/refit.h"

namespace tutrace {
namespace {

constexpr double kTolerance = 1e-9;

AnimatedPolygon framesOf(const std::vector<Polygon>& frames) {
  AnimatedPolygon p;
  p.vertex_count = static_cast<int>(frames.front().size());
  p.frame_count = static_cast<int>(frames.size());
  for (const Polygon& f : frames) p.points.insert(p.points.end(), f.begin(), f.end());
  return p;
}

RefitResult refit(const std::vector<Polygon>& shapes, std::vector<Polygon> boundaries, double max_shift) {
  const FrameBoundaries indexed(std::move(boundaries));
  RefitParams params;
  params.enabled = true;
  params.max_shift = max_shift;
  return refitToBoundary(framesOf(shapes), indexed, params);
}

Polygon refitOne(const Polygon& shape, const Polygon& boundary, double max_shift) {
  return refit({shape}, {boundary}, max_shift).polygon.frame(0);
}

// The outline of `corners` sampled about every `spacing` px, each corner a sample.
Polygon outline(const Polygon& corners, double spacing) {
  Polygon points;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const int steps = static_cast<int>(std::ceil(distance(a, b) / spacing));
    for (int j = 0; j < steps; ++j) points.push_back(lerp(a, b, static_cast<double>(j) / steps));
  }
  return points;
}

Vec2 unit(Vec2 v) { return (1.0 / norm(v)) * v; }

// A line as n . p = offset, n a unit normal.
struct NormalLine {
  Vec2 normal;
  double offset = 0;
};

// Total least squares through boundary[first..last] (circular, inclusive): the normal
// is the eigenvector of the scatter matrix's smaller eigenvalue.
NormalLine fitLine(const Polygon& boundary, int first, int last) {
  const int n = static_cast<int>(boundary.size());
  std::vector<Vec2> span;
  for (int k = first;; k = (k + 1) % n) {
    span.push_back(boundary[static_cast<std::size_t>(k)]);
    if (k == last) break;
  }
  Vec2 mean;
  for (Vec2 p : span) mean = mean + p;
  mean = (1.0 / static_cast<double>(span.size())) * mean;
  double sxx = 0, sxy = 0, syy = 0;
  for (Vec2 p : span) {
    sxx += (p.x - mean.x) * (p.x - mean.x);
    sxy += (p.x - mean.x) * (p.y - mean.y);
    syy += (p.y - mean.y) * (p.y - mean.y);
  }
  const double smaller = 0.5 * (sxx + syy) - std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  const Vec2 from_row1{sxy, smaller - sxx}, from_row2{smaller - syy, sxy};
  const Vec2 normal = unit(squaredNorm(from_row1) > squaredNorm(from_row2) ? from_row1 : from_row2);
  return {normal, dot(normal, mean)};
}

Vec2 intersection(const NormalLine& a, const NormalLine& b) {
  const double det = a.normal.x * b.normal.y - a.normal.y * b.normal.x;
  return {(a.offset * b.normal.y - b.offset * a.normal.y) / det, (a.normal.x * b.offset - b.normal.x * a.offset) / det};
}

// The refit of one frame of distinct vertices whose neighbouring lines are well apart.
Polygon referenceRefit(const Polygon& shape, const Polygon& boundary, double max_shift) {
  const int m = static_cast<int>(shape.size());
  std::vector<int> anchor(shape.size());
  for (int v = 0; v < m; ++v) {
    int best = 0;
    for (int k = 1; k < static_cast<int>(boundary.size()); ++k)
      if (distance(boundary[k], shape[v]) < distance(boundary[best], shape[v])) best = k;
    anchor[v] = best;
  }
  std::vector<NormalLine> lines;
  for (int v = 0; v < m; ++v) lines.push_back(fitLine(boundary, anchor[v], anchor[(v + 1) % m]));
  Polygon result;
  for (int v = 0; v < m; ++v) {
    const Vec2 corner = intersection(lines[(v + m - 1) % m], lines[v]);
    const double moved = distance(corner, shape[v]);
    result.push_back(moved <= max_shift ? corner : shape[v] + (max_shift / moved) * (corner - shape[v]));
  }
  return result;
}

void expectNear(const Polygon& actual, const Polygon& expected, double tolerance = kTolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t v = 0; v < actual.size(); ++v) {
    EXPECT_NEAR(actual[v].x, expected[v].x, tolerance) << "vertex " << v;
    EXPECT_NEAR(actual[v].y, expected[v].y, tolerance) << "vertex " << v;
  }
}

// A convex quadrilateral with no side along an axis, and a polygon near its corners:
// each corner pushed 0.3 px outwards along its bisector (its nearest boundary point is
// still the corner), plus one vertex 0.3 px off the middle of the first side.
struct QuadCase {
  Polygon corners{{3, 2}, {27, 6}, {22, 21}, {5, 17}};
  Polygon boundary = outline(corners, 0.5);
  Polygon shape;
  Polygon expected;  // where every vertex of `shape` belongs
  QuadCase() {
    const int n = static_cast<int>(corners.size());
    for (int i = 0; i < n; ++i) {
      const Vec2 c = corners[i];
      const Vec2 out = unit(unit(c - corners[(i + n - 1) % n]) + unit(c - corners[(i + 1) % n]));
      shape.push_back(c + 0.3 * out);
      expected.push_back(c);
      if (i == 0) {
        // The sample nearest the side's middle, and a point above it on the side's normal.
        const Vec2 side = corners[1] - corners[0];
        const Vec2 foot = boundary[static_cast<std::size_t>(std::lround(0.5 * std::ceil(norm(side) / 0.5)))];
        const Vec2 normal = unit(Vec2{side.y, -side.x});
        shape.push_back(foot + 0.3 * normal);
        expected.push_back(foot);
      }
    }
  }
};

TEST(Refit, VerticesLandOnTheCornersOfStraightSides) {
  const QuadCase quad;
  // The corners are where the sides' lines meet; the vertex between two collinear
  // edges (lines too close to parallel to intersect) drops onto their common line.
  const Polygon fitted = refitOne(quad.shape, quad.boundary, 2.0);
  expectNear(fitted, quad.expected);
  // Already on the corners: nothing moves.
  expectNear(refitOne(quad.expected, quad.boundary, 2.0), quad.expected);
}

TEST(Refit, MatchesThePlainComputationOnACircle) {
  // 10 vertices on a sampled circle: every edge is a chord inside the boundary; the
  // refit moves each vertex out to where its arcs' fitted lines meet, beyond the circle.
  const Vec2 centre{30, 30};
  const double radius = 20;
  Polygon circle;
  for (int k = 0; k < 240; ++k) {
    const double a = 2 * std::numbers::pi * k / 240;
    circle.push_back(centre + radius * Vec2{std::cos(a), std::sin(a)});
  }
  Polygon shape;
  for (int k = 0; k < 240; k += 24) shape.push_back(circle[static_cast<std::size_t>(k)]);
  const Polygon fitted = refitOne(shape, circle, 10.0);
  expectNear(fitted, referenceRefit(shape, circle, 10.0));
  for (std::size_t v = 0; v < shape.size(); ++v) EXPECT_GT(distance(fitted[v], centre), radius + 0.1) << v;

  // Capped: each vertex moves max_shift towards the same point, never farther.
  for (double cap : {0.05, 0.3}) {
    const Polygon capped = refitOne(shape, circle, cap);
    expectNear(capped, referenceRefit(shape, circle, cap));
    for (std::size_t v = 0; v < shape.size(); ++v) EXPECT_NEAR(distance(capped[v], shape[v]), cap, kTolerance) << v;
  }
}

TEST(Refit, ShiftNeverExceedsTheCap) {
  const QuadCase quad;
  for (double cap : {0.0, 0.1, 0.2, 0.29}) {
    const Polygon fitted = refitOne(quad.shape, quad.boundary, cap);
    for (std::size_t v = 0; v < fitted.size(); ++v) {
      EXPECT_LE(distance(fitted[v], quad.shape[v]), cap + 1e-12) << "cap " << cap << ", vertex " << v;
      // Towards the same place as without the cap (every free move here is 0.3 px).
      const Vec2 towards = quad.shape[v] + (cap / 0.3) * (quad.expected[v] - quad.shape[v]);
      EXPECT_NEAR(distance(fitted[v], towards), 0.0, kTolerance) << "cap " << cap << ", vertex " << v;
    }
  }
}

TEST(Refit, CoincidentVerticesMoveTogether) {
  // The quadrilateral's polygon with its second corner tripled and its first one
  // repeated at the end (a run across the wrap-around): each run moves as the one
  // vertex it stands for.
  const QuadCase quad;
  const Polygon single = refitOne(quad.shape, quad.boundary, 2.0);
  const std::vector<int> copies_of{0, 1, 2, 2, 2, 3, 4, 0};
  Polygon shape;
  for (int v : copies_of) shape.push_back(quad.shape[static_cast<std::size_t>(v)]);
  const Polygon fitted = refitOne(shape, quad.boundary, 2.0);
  for (std::size_t i = 0; i < copies_of.size(); ++i) {
    EXPECT_EQ(fitted[i].x, single[static_cast<std::size_t>(copies_of[i])].x) << i;
    EXPECT_EQ(fitted[i].y, single[static_cast<std::size_t>(copies_of[i])].y) << i;
  }
}

TEST(Refit, FrameThatWouldCrossItselfKeepsItsInput) {
  // A square with a V notch from the top reaching down to 1 px above the bottom side.
  // Frame 0's boundary is that polygon's own outline, its vertices 0.3 px off: the
  // refit puts them back. Frame 1's boundary has a flat-bottomed notch whose sides'
  // lines meet below the bottom side: the notch vertex would move 2 px down, across it.
  const Polygon notched{{0, 0}, {10, 0}, {10, 10}, {5, 1}, {0, 10}};
  const Polygon off{{-0.2, -0.2}, {10.2, -0.2}, {10.2, 10.3}, {5, 0.7}, {-0.2, 10.3}};
  const Polygon flat_notch = outline({{0, 0}, {10, 0}, {10, 10}, {6, 1}, {4, 1}, {0, 10}}, 0.5);
  const Polygon crossing = referenceRefit(notched, flat_notch, 2.0);
  ASSERT_LT(crossing[3].y, crossing[0].y);  // the notch vertex below the bottom side
  ASSERT_LT(crossing[3].y, crossing[1].y);

  const RefitResult r = refit({off, notched}, {outline(notched, 0.5), flat_notch}, 2.0);
  EXPECT_EQ(r.frames_reverted, 1);
  expectNear(r.polygon.frame(0), notched);
  EXPECT_EQ(r.polygon.frame(1), notched);
  // With a cap that keeps the notch vertex above the bottom side, frame 1 is refit.
  const RefitResult near = refit({off, notched}, {outline(notched, 0.5), flat_notch}, 0.5);
  EXPECT_EQ(near.frames_reverted, 0);
  expectNear(near.polygon.frame(1), referenceRefit(notched, flat_notch, 0.5));
}

TEST(Refit, DisabledOrMismatchedInput) {
  const QuadCase quad;
  const FrameBoundaries one(std::vector<Polygon>{quad.boundary});
  const AnimatedPolygon shape = framesOf({quad.shape});
  const RefitResult off = refitToBoundary(shape, one, RefitParams{});
  EXPECT_EQ(off.polygon.points, shape.points);
  EXPECT_EQ(off.frames_reverted, 0);
  RefitParams on;
  on.enabled = true;
  EXPECT_THROW(refitToBoundary(framesOf({quad.shape, quad.shape}), one, on), std::logic_error);
}

}  // namespace
}  // namespace tutrace
