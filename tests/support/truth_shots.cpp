#include "truth_shots.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "support/segment_grid.h"
#include "synthetic_shots.h"
#include "tutrace/raster.h"

namespace tutrace::synthetic {

// Its own copy of the outlines, which the grids point into: a copied TruthShot shares it.
struct TruthShot::FlowIndex {
  std::vector<Polygon> outlines;
  std::vector<detail::SegmentGrid> grids;
};

namespace {

constexpr double kPi = std::numbers::pi;

Vec2 unit(Vec2 v) {
  const double length = norm(v);
  return length > 0.0 ? (1.0 / length) * v : Vec2{};
}
Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }
Vec2 rotated(Vec2 v, double angle) {
  return {std::cos(angle) * v.x - std::sin(angle) * v.y, std::sin(angle) * v.x + std::cos(angle) * v.y};
}

// The outlines rasterized, passed through `noise` when given, then cleaned.
TruthShot finish(std::string name, std::vector<Polygon> outlines, int width, int height,
                 const std::function<BitMask(const BitMask&)>& noise = {}) {
  // Every outline the same way round (the material order is kept either way).
  if (!outlines.empty() && signedArea(outlines.front()) < 0.0)
    for (Polygon& outline : outlines) std::reverse(outline.begin(), outline.end());
  std::vector<BitMask> raw;
  for (const Polygon& outline : outlines) {
    BitMask mask = rasterizePolygon(outline, width, height);
    raw.push_back(noise ? noise(mask) : std::move(mask));
  }
  TruthShot shot;
  shot.name = std::move(name);
  auto index = std::make_shared<TruthShot::FlowIndex>();
  index->outlines = outlines;
  index->grids.reserve(outlines.size());
  for (const Polygon& outline : index->outlines) index->grids.emplace_back(outline);
  shot.index = std::move(index);
  shot.outlines = std::move(outlines);
  shot.masks = assembleShot(std::move(raw));
  return shot;
}

// A closed polygon through `corners` with each side cut into as many samples as it is
// long in px on `reference` (the same corners on the shot's first frame), so the
// samples of a side are the same points of the object on every frame.
Polygon subdivide(const std::vector<Vec2>& corners, const std::vector<Vec2>& reference) {
  Polygon outline;
  const std::size_t n = corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int pieces = std::max(1, static_cast<int>(std::ceil(distance(reference[i], reference[(i + 1) % n]))));
    for (int k = 0; k < pieces; ++k) outline.push_back(lerp(corners[i], corners[(i + 1) % n], static_cast<double>(k) / pieces));
  }
  return outline;
}

std::vector<Polygon> orbitOutlines(int frames, int width, int height) {
  const double k = height / 480.0, orbit = 130.0 * k, step = 14.0 * k;  // px a frame along the orbit
  const int samples = 720;
  std::vector<Polygon> outlines;
  for (int f = 0; f < frames; ++f) {
    const double along = step / orbit * f, turn = 5.0 * kPi / 180.0 * f;
    const Vec2 centre{width * 0.5 + orbit * std::cos(along), height * 0.5 + orbit * std::sin(along)};
    Polygon outline;
    for (int j = 0; j < samples; ++j) {
      const double a = 2.0 * kPi * j / samples, r = 70.0 * k * (1.0 + 0.22 * std::cos(5.0 * a));
      outline.push_back(centre + rotated({r * std::cos(a), r * std::sin(a)}, turn));
    }
    outlines.push_back(std::move(outline));
  }
  return outlines;
}

}  // namespace

Vec2 TruthShot::flow(int frame, Vec2 p) const {
  const long long i = static_cast<long long>(frame) - masks.first_frame;
  if (!index || i < 0 || i + 1 >= static_cast<long long>(index->outlines.size())) return p;
  const Polygon& from = index->outlines[static_cast<std::size_t>(i)];
  const Polygon& to = index->outlines[static_cast<std::size_t>(i) + 1];
  const std::size_t n = from.size();
  // The nearest edge: its distance from the grid, then the edges of the box that far
  // around p (the nearest one among them).
  const detail::SegmentGrid& grid = index->grids[static_cast<std::size_t>(i)];
  const double reach = grid.distanceTo(p) * (1.0 + 1e-9) + 1e-9;
  double best = std::numeric_limits<double>::infinity(), best_t = 0.0;
  std::size_t best_edge = 0;
  grid.forEachCandidate(p - Vec2{reach, reach}, p + Vec2{reach, reach}, [&](int e) {
    const Vec2 a = from[static_cast<std::size_t>(e)], ab = from[(static_cast<std::size_t>(e) + 1) % n] - a;
    const double length2 = squaredNorm(ab);
    const double t = length2 > 0.0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const double d2 = squaredNorm(p - (a + t * ab));
    if (d2 < best) {
      best = d2;
      best_t = t;
      best_edge = static_cast<std::size_t>(e);
    }
    return false;
  });
  // p in the frame of its nearest edge (the point at best_t, the edge's direction and
  // normal), rebuilt on the same edge of the next outline: exact for a rigid motion.
  const Vec2 a = from[best_edge], b = from[(best_edge + 1) % n];
  const Vec2 q = lerp(a, b, best_t), u = unit(b - a), v = perpendicular(u);
  const Vec2 a2 = to[best_edge], b2 = to[(best_edge + 1) % n];
  const Vec2 q2 = lerp(a2, b2, best_t), u2 = unit(b2 - a2), v2 = perpendicular(u2);
  return q2 + dot(p - q, u) * u2 + dot(p - q, v) * v2;
}

TruthShot rigidOrbit(int frames, int width, int height) {
  return finish("rigid_orbit", orbitOutlines(frames, width, height), width, height);
}

TruthShot noisyRigidOrbit(int frames, int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  return finish("noisy_rigid_orbit", orbitOutlines(frames, width, height), width, height,
                [&](const BitMask& clean) { return withBoundaryNoise(clean, rng); });
}

TruthShot swimmingWorm(int frames, int width, int height) {
  const double k = height / 480.0, length = 220.0 * k, amplitude = 20.0 * k, wavelength = 140.0 * k;
  const int side = 300, cap = 24;
  std::vector<Polygon> outlines;
  for (int f = 0; f < frames; ++f) {
    const double head = width * 0.62 + 2.0 * k * f, phase = 0.35 * f;
    // The body's centreline at s px behind the head, its unit tangent (towards the
    // tail) and its half width.
    auto centre = [&](double s) {
      return Vec2{head - s, height * 0.5 + amplitude * std::sin(2.0 * kPi * s / wavelength - phase)};
    };
    auto tangent = [&](double s) {
      return unit({-1.0, amplitude * 2.0 * kPi / wavelength * std::cos(2.0 * kPi * s / wavelength - phase)});
    };
    auto radius = [&](double s) { return 16.0 * k * (1.0 - 0.6 * std::pow(s / length, 1.5)); };
    Polygon outline;
    for (int j = 0; j < side; ++j) {  // one side, head to tail
      const double s = length * j / (side - 1);
      outline.push_back(centre(s) + radius(s) * perpendicular(tangent(s)));
    }
    for (int j = 1; j < cap; ++j) {  // round the tail
      const double a = kPi * j / cap;
      outline.push_back(centre(length) + radius(length) * (std::cos(a) * perpendicular(tangent(length)) + std::sin(a) * tangent(length)));
    }
    for (int j = side - 1; j >= 0; --j) {  // the other side, tail to head
      const double s = length * j / (side - 1);
      outline.push_back(centre(s) - radius(s) * perpendicular(tangent(s)));
    }
    for (int j = 1; j < cap; ++j) {  // round the head
      const double a = kPi * j / cap;
      outline.push_back(centre(0.0) - radius(0.0) * (std::cos(a) * perpendicular(tangent(0.0)) + std::sin(a) * tangent(0.0)));
    }
    outlines.push_back(std::move(outline));
  }
  return finish("swimming_worm", std::move(outlines), width, height);
}

TruthShot breathingBlob(int frames, int width, int height) {
  const double k = height / 480.0;
  const int samples = 720;
  std::vector<Polygon> outlines;
  for (int f = 0; f < frames; ++f) {
    const Vec2 centre{width * 0.5 + 0.5 * k * f, height * 0.5};
    const double breath = 1.0 + 0.18 * std::sin(2.0 * kPi * f / 24.0);
    Polygon outline;
    for (int j = 0; j < samples; ++j) {
      const double a = 2.0 * kPi * j / samples;
      const double r = 90.0 * k * breath * (1.0 + 0.12 * std::cos(3.0 * a) + 0.05 * std::sin(5.0 * a));
      outline.push_back(centre + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    outlines.push_back(std::move(outline));
  }
  return finish("breathing_blob", std::move(outlines), width, height);
}

TruthShot walkingLegs(int frames, int width, int height) {
  const double k = height / 480.0, half_torso = 60.0 * k, torso = 120.0 * k, hinge = 15.5 * k, half_leg = 14.0 * k;
  const double leg = 150.0 * k, swing = 22.0 * kPi / 180.0;
  // The corners at frame f: the torso's, then each leg's four (a rectangle hinged at the
  // hip line, tilted by theta, outward): together at theta 0, the inner sides 3 px apart.
  auto corners = [&](int f) {
    const double theta = swing * 0.5 * (1.0 - std::cos(2.0 * kPi * f / 30.0));
    const double cx = width * 0.3 + 3.0 * k * f, hip = height * 0.42 + 3.0 * k * std::sin(2.0 * kPi * f / 15.0);
    const Vec2 right_hinge{cx + hinge, hip}, left_hinge{cx - hinge, hip};
    const Vec2 right_down{std::sin(theta), std::cos(theta)}, right_out{std::cos(theta), -std::sin(theta)};
    const Vec2 left_down{-std::sin(theta), std::cos(theta)}, left_out{-std::cos(theta), -std::sin(theta)};
    return std::vector<Vec2>{{cx - half_torso, hip - torso},
                             {cx + half_torso, hip - torso},
                             {cx + half_torso, hip},
                             right_hinge + half_leg * right_out,
                             right_hinge + leg * right_down + half_leg * right_out,
                             right_hinge + leg * right_down - half_leg * right_out,
                             right_hinge - half_leg * right_out,
                             left_hinge - half_leg * left_out,
                             left_hinge + leg * left_down - half_leg * left_out,
                             left_hinge + leg * left_down + half_leg * left_out,
                             left_hinge + half_leg * left_out,
                             {cx - half_torso, hip}};
  };
  const std::vector<Vec2> reference = corners(0);
  std::vector<Polygon> outlines;
  for (int f = 0; f < frames; ++f) outlines.push_back(subdivide(corners(f), reference));
  return finish("walking_legs", std::move(outlines), width, height);
}

std::vector<TruthShot> truthShots() {
  std::vector<TruthShot> shots;
  shots.push_back(rigidOrbit());
  shots.push_back(noisyRigidOrbit());
  shots.push_back(swimmingWorm());
  shots.push_back(breathingBlob());
  shots.push_back(walkingLegs());
  return shots;
}

AnimatedShape shapeFollowingTruth(const TruthShot& shot, int step, int slide) {
  AnimatedShape shape;
  shape.width = shot.masks.width;
  shape.height = shot.masks.height;
  shape.first_frame = shot.masks.first_frame;
  shape.last_frame = shot.masks.lastFrame();
  for (std::size_t i = 0; i < shot.outlines.size(); ++i) {
    const Polygon& outline = shot.outlines[i];
    const long long samples = static_cast<long long>(outline.size());
    Keyframe key{shot.masks.first_frame + static_cast<int>(i), {}};
    for (long long j = 0; j + step <= samples; j += step)
      key.points.push_back(outline[static_cast<std::size_t>((j + slide * static_cast<long long>(i)) % samples)]);
    shape.keyframes.push_back(std::move(key));
  }
  return shape;
}

}  // namespace tutrace::synthetic
