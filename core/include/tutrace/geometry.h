// Plain 2-D geometry shared by every stage.
// Coordinate convention (fixed once for the whole project): pixels, origin at the
// top-left corner of the image, x right, y down; pixel (i, j) covers [i, i+1] x [j, j+1].
// Exporters are the only place that convert to other conventions.
#pragma once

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

// Distance from p to the segment [a, b] (a == b is a point), and its square.
double pointSegmentDistanceSquared(Vec2 p, Vec2 a, Vec2 b);
inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) { return std::sqrt(pointSegmentDistanceSquared(p, a, b)); }

// True when segments [a, b] and [c, d] cross at a single interior point of both
// ("proper" crossing). Touching at an endpoint, collinear overlap and zero-length
// segments are not proper crossings; they are counted separately by the simplicity check.
bool segmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// Shoelace signed area in image coordinates (y down). Tutrace orients every
// contour so that this is positive (clockwise as seen on screen).
double signedArea(const Polygon& polygon);

double perimeter(const Polygon& polygon);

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
