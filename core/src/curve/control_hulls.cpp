#include "curve/control_hulls.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "curve/curve_crossings.h"

namespace tutrace::detail {
namespace {

using ControlQuad = std::array<Vec2, 4>;

// Hulls must be apart by this much (px along a unit axis; radians seen from a shared
// anchor) to count as disjoint: far above the rounding of pixel coordinates in double
// precision, so a checker that applies the transform itself sees them apart too.
constexpr double kApartPx = 1e-7;
constexpr double kApartRadians = 1e-9;

ControlQuad segmentQuad(const Polygon& controls, int i, int n) {
  const int j = i + 1 < n ? i + 1 : 0;
  return {controls[3 * i + 1], controls[3 * i + 2], controls[3 * j], controls[3 * j + 1]};
}

// Whether some axis separates the two point sets strictly: for convex hulls one of
// their edges' normals does, or for a degenerate hull (a segment, a point) the
// direction between two points; every pair of points of either set gives both axes.
bool hullsApart(const ControlQuad& a, const ControlQuad& b) {
  const auto separates = [&](Vec2 axis) {
    const double length = std::hypot(axis.x, axis.y);
    if (length == 0.0) return false;
    double a_lo = INFINITY, a_hi = -INFINITY, b_lo = INFINITY, b_hi = -INFINITY;
    for (const Vec2& p : a) a_lo = std::min(a_lo, dot(p, axis)), a_hi = std::max(a_hi, dot(p, axis));
    for (const Vec2& p : b) b_lo = std::min(b_lo, dot(p, axis)), b_hi = std::max(b_hi, dot(p, axis));
    return b_lo - a_hi > kApartPx * length || a_lo - b_hi > kApartPx * length;
  };
  for (const ControlQuad* set : {&a, &b})
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Vec2 d = (*set)[j] - (*set)[i];
        if (separates({-d.y, d.x}) || separates(d)) return true;
      }
  for (const Vec2& p : a)
    for (const Vec2& q : b)
      if (separates(q - p)) return true;
  return false;
}

// The directions from `anchor` to a segment's other control points as an arc
// [start, start + width] of radians, which holds the hull near the anchor. false when
// the hull surrounds the anchor; width < 0 when every point is the anchor.
bool directionArc(Vec2 anchor, const ControlQuad& quad, double& start, double& width) {
  std::array<double, 4> angles;
  int count = 0;
  for (const Vec2& p : quad)
    if (p.x != anchor.x || p.y != anchor.y) angles[count++] = std::atan2(p.y - anchor.y, p.x - anchor.x);
  if (count == 0) return width = -1.0, true;
  for (int i = 1; i < count; ++i)  // at most three: an insertion sort
    for (int j = i; j > 0 && angles[j - 1] > angles[j]; --j) std::swap(angles[j - 1], angles[j]);
  // The widest gap between neighbouring directions; the arc is the rest of the circle.
  double widest = -1.0;
  int after = 0;
  for (int i = 0; i < count; ++i) {
    double gap = (i + 1 < count ? angles[i + 1] : angles[0] + 2.0 * std::numbers::pi) - angles[i];
    if (count == 1) gap = 2.0 * std::numbers::pi;
    if (gap > widest) widest = gap, after = i + 1 < count ? i + 1 : 0;
  }
  if (widest <= std::numbers::pi) return false;
  start = angles[after];
  width = 2.0 * std::numbers::pi - widest;
  return true;
}

// Whether the hulls of two neighbouring segments meet only at their shared anchor:
// seen from it, their arcs of directions keep apart.
bool meetOnlyAt(Vec2 anchor, const ControlQuad& a, const ControlQuad& b) {
  double a_start = 0.0, a_width = 0.0, b_start = 0.0, b_width = 0.0;
  if (!directionArc(anchor, a, a_start, a_width) || !directionArc(anchor, b, b_start, b_width)) return false;
  if (a_width < 0.0 || b_width < 0.0) return true;
  const double turn = 2.0 * std::numbers::pi;
  const double b_after_a = std::fmod(b_start - a_start + 2.0 * turn, turn);
  const double a_after_b = std::fmod(a_start - b_start + 2.0 * turn, turn);
  return b_after_a > a_width + kApartRadians && a_after_b > b_width + kApartRadians;
}

Box quadBox(const ControlQuad& q) {
  Box box{q[0].x, q[0].y, q[0].x, q[0].y};
  for (const Vec2& p : q)
    box.min_x = std::min(box.min_x, p.x), box.min_y = std::min(box.min_y, p.y), box.max_x = std::max(box.max_x, p.x),
    box.max_y = std::max(box.max_y, p.y);
  return box;
}

}  // namespace

std::vector<HullOverlap> overlappingControlHulls(const Polygon& controls) {
  const int n = static_cast<int>(controls.size() / 3);
  std::vector<HullOverlap> out;
  if (n < 2) return out;
  std::vector<ControlQuad> quads(static_cast<std::size_t>(n));
  std::vector<Box> boxes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) quads[i] = segmentQuad(controls, i, n), boxes[i] = quadBox(quads[i]);
  const auto chord = [&](int i) {
    const ControlQuad& q = quads[static_cast<std::size_t>(i)];
    return ControlQuad{q[0], q[0], q[3], q[3]};
  };
  for (int i = 0; i < (n > 2 ? n : 1); ++i) {
    const int j = i + 1 < n ? i + 1 : 0;
    const int shared[2] = {j, i};  // two segments share both their anchors
    for (int k = 0; k < (n == 2 ? 2 : 1); ++k) {
      const Vec2 anchor = controls[3 * shared[k] + 1];
      if (!meetOnlyAt(anchor, quads[i], quads[j])) out.push_back({i, j, !meetOnlyAt(anchor, chord(i), chord(j))});
    }
  }
  // Non-adjacent pairs: a sweep over the boxes by their left side.
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return boxes[a].min_x < boxes[b].min_x; });
  std::vector<int> active;
  for (const int i : order) {
    std::erase_if(active, [&](int other) { return boxes[other].max_x < boxes[i].min_x; });
    for (const int other : active) {
      const int apart = std::abs(i - other);
      if (apart == 1 || apart == n - 1) continue;
      if (boxes[i].min_y > boxes[other].max_y || boxes[other].min_y > boxes[i].max_y) continue;
      if (!hullsApart(quads[i], quads[other]))
        out.push_back({std::min(i, other), std::max(i, other), !hullsApart(chord(i), chord(other))});
    }
    active.push_back(i);
  }
  return out;
}

int separateControlHulls(FittedKeyResult& keys, int frames) {
  const int key_count = static_cast<int>(keys.keyframes.size());
  if (key_count == 0 || keys.key_points.front().size() < 6) return 0;
  const int n = static_cast<int>(keys.key_points.front().size() / 3);
  // halvings[k * n + s]: how often segment s's handles were halved at key k.
  std::vector<int> halvings(static_cast<std::size_t>(key_count) * static_cast<std::size_t>(n), 0);
  std::vector<char> shorten(halvings.size(), 0);
  const auto at = [&](double t, Polygon& controls) {
    const auto next = std::lower_bound(keys.keyframes.begin(), keys.keyframes.end(), t);
    const int k1 = std::min(static_cast<int>(next - keys.keyframes.begin()), key_count - 1);
    const int k0 = next != keys.keyframes.end() && *next == t ? k1 : std::max(k1 - 1, 0);
    const Polygon& a = keys.key_points[k0];
    const Polygon& b = keys.key_points[k1];
    const double span = keys.keyframes[k1] - keys.keyframes[k0];
    const double w = span > 0.0 ? std::clamp((t - keys.keyframes[k0]) / span, 0.0, 1.0) : 0.0;
    controls.resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) controls[i] = a[i] + w * (b[i] - a[i]);
    return std::pair{k0, k1};
  };
  // A segment whose chord meets another's keeps its handles at the keys bracketing that
  // frame (shortened, its curve could cross where the handles bent it clear), and so
  // does a segment whose hull meets a kept one's at a frame those keys bracket:
  // shortened alone, its curve could move into the kept one's.
  Polygon controls;
  std::vector<std::vector<HullOverlap>> overlaps(static_cast<std::size_t>(2 * frames - 1));
  std::vector<std::pair<int, int>> brackets(overlaps.size());
  std::vector<char> keep(halvings.size(), 0);
  const auto slot = [n](int k, int s) { return static_cast<std::size_t>(k) * static_cast<std::size_t>(n) + static_cast<std::size_t>(s); };
  for (int round = 0; round <= kHandleHalvings; ++round) {
    std::fill(shorten.begin(), shorten.end(), 0);
    // Every frame each round: between keys shortened unevenly a handle may turn, so a
    // frame found clear may not stay so.
    for (std::size_t half = 0; half < overlaps.size(); ++half) {
      brackets[half] = at(0.5 * static_cast<double>(half), controls);
      overlaps[half] = overlappingControlHulls(controls);
    }
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t half = 0; half < overlaps.size(); ++half) {
        const auto [k0, k1] = brackets[half];
        for (const HullOverlap& o : overlaps[half]) {
          const std::size_t pair[4] = {slot(k0, o.a), slot(k1, o.a), slot(k0, o.b), slot(k1, o.b)};
          const bool kept = o.chords_overlap || keep[pair[0]] || keep[pair[1]] || keep[pair[2]] || keep[pair[3]];
          for (const std::size_t at_key : pair)
            if (kept && !keep[at_key]) keep[at_key] = 1, grew = true;
        }
      }
    }
    bool any = false;
    for (std::size_t half = 0; half < overlaps.size(); ++half) {
      const auto [k0, k1] = brackets[half];
      for (const HullOverlap& o : overlaps[half]) {
        if (keep[slot(k0, o.a)]) continue;
        for (const int s : {o.a, o.b}) shorten[slot(k0, s)] = shorten[slot(k1, s)] = 1;
        any = true;
      }
    }
    if (!any) break;
    for (int k = 0; k < key_count; ++k)
      for (int s = 0; s < n; ++s) {
        const std::size_t at_key = slot(k, s);
        if (!shorten[at_key] || halvings[at_key] == kHandleHalvings) continue;
        const double kept = ++halvings[at_key] == kHandleHalvings ? 0.0 : 0.5;
        Polygon& key = keys.key_points[k];
        const int j = s + 1 < n ? s + 1 : 0;
        key[3 * s + 2] = key[3 * s + 1] + kept * (key[3 * s + 2] - key[3 * s + 1]);  // anchor s's out
        key[3 * j] = key[3 * j + 1] + kept * (key[3 * j] - key[3 * j + 1]);            // anchor j's in
      }
  }
  int changed = 0;
  for (int k = 0; k < key_count; ++k)
    changed += std::any_of(halvings.begin() + static_cast<std::ptrdiff_t>(k) * n,
                           halvings.begin() + static_cast<std::ptrdiff_t>(k + 1) * n, [](int h) { return h > 0; });
  return changed;
}

}  // namespace tutrace::detail
