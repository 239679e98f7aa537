// Plain 2-D geometry shared by every stage.
// Coordinate convention (fixed once for the whole project): pixels, origin at the
// top-left corner of the image, x right, y down; pixel (i, j) covers [i, i+1] x [j, j+1].
// Exporters are the only place that convert to other conventions.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace tutrace {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// sqrt of the sum, not std::hypot: pixel coordinates never overflow, and hypot is
// several times slower in the distance queries that dominate pruning.
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline double squaredNorm(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
inline Vec2 lerp(Vec2 a, Vec2 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

// A closed polygon: vertex i is joined to vertex (i + 1) % size().
using Polygon = std::vector<Vec2>;

// Squared distance from p to the segment from a along ab (len2 = |ab|^2, 0 for a point).
// Inline: spatial indexes compute segments in this form and must get the same bits.
inline double segmentDistanceSquared(Vec2 p, Vec2 a, Vec2 ab, double len2) {
  if (len2 <= 0.0) return squaredNorm(p - a);
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return squaredNorm(p - (a + t * ab));
}

// Distance from p to the segment [a, b] (a == b is a point), and its square.
inline double pointSegmentDistanceSquared(Vec2 p, Vec2 a, Vec2 b) {
  return segmentDistanceSquared(p, a, b - a, squaredNorm(b - a));
}
inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) { return std::sqrt(pointSegmentDistanceSquared(p, a, b)); }

// Orientations o1, o2 of two points against a line of strictly opposite signs: the
// points stand strictly on both sides of it.
inline bool strictlyOpposite(double o1, double o2) { return (o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0); }

// True when the closed bounding boxes of segments [a, b] and [c, d] meet.
inline bool segmentBoxesMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <= std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
         std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <= std::min(std::max(a.y, b.y), std::max(c.y, d.y));
}

// True when segments [a, b] and [c, d] cross at a single interior point of both
// ("proper" crossing). Touching at an endpoint, collinear overlap and zero-length
// segments are not proper crossings; they are counted separately by the simplicity check.
// Inline: hot in the crossing queries. Opposite strict orientation signs on both sides,
// the second pair only when the first straddles (most pairs tested do not). The boxes
// must meet too: a crossing lies in both, and rounded orientations of nearly collinear
// segments can straddle while the boxes miss; requiring it makes every crossing query
// (whatever grid or prefilter it uses) report the same pairs.
inline bool segmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return strictlyOpposite(cross(b - a, c - a), cross(b - a, d - a)) &&
         strictlyOpposite(cross(d - c, a - c), cross(d - c, b - c)) && segmentBoxesMeet(a, b, c, d);
}

// Shoelace signed area in image coordinates (y down). Tutrace orients every
// contour so that this is positive (clockwise as seen on screen).
double signedArea(const Polygon& polygon);

double perimeter(const Polygon& polygon);

// Axis-aligned bounding box of the vertices (all zero for an empty polygon).
struct Box {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};
Box boundingBox(const Polygon& polygon);

// Pairs of non-adjacent edges (i, j), i < j, that cross properly. Edge i joins
// vertex i to i+1. O(n log n + k) typical via a uniform grid; exact predicates.
struct Crossing {
  int edge_a = 0;
  int edge_b = 0;
};
std::vector<Crossing> findProperCrossings(const Polygon& polygon);

// Convenience: findProperCrossings(polygon).empty().
bool isSimple(const Polygon& polygon);

}  // namespace tutrace
