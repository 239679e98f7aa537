// The transform box's arithmetic: bounds, a drag's transform, the moves it makes.
#include "editor/transform_box.h"

#include <algorithm>
#include <cmath>

namespace tutrace::app {

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// `now` over `then`, 1 when `then` is too small to measure against.
double ratio(double now, double then) { return std::abs(then) < 1e-9 ? 1.0 : std::max(kMinBoxScale, now / then); }

}  // namespace

ImageBox selectionBounds(const Polygon& points, const std::set<int>& selection) {
  ImageBox box;
  for (int p : selection) {
    if (p < 0 || p >= static_cast<int>(points.size())) continue;
    const Vec2 at = points[static_cast<std::size_t>(p)];
    if (box.empty) box.min = box.max = at;
    box.min = {std::min(box.min.x, at.x), std::min(box.min.y, at.y)};
    box.max = {std::max(box.max.x, at.x), std::max(box.max.y, at.y)};
    box.empty = false;
  }
  return box;
}

SelectionTransform boxDragTransform(BoxPart part, Vec2 pivot, Vec2 press, Vec2 mouse) {
  SelectionTransform t;
  t.pivot = pivot;
  const Vec2 from = press - pivot, to = mouse - pivot;
  switch (part) {
    case BoxPart::Move: t.offset = mouse - press; break;
    case BoxPart::Corner: t.scale = ratio(norm(to), norm(from)); break;
    case BoxPart::EdgeX: t.scale = ratio(to.x, from.x); break;
    case BoxPart::EdgeY: t.scale = ratio(to.y, from.y); break;
    case BoxPart::Rotate: {
      // y points down: a turn counter-clockwise on screen is a positive SelectionTransform angle.
      double degrees = -(std::atan2(to.y, to.x) - std::atan2(from.y, from.x)) * kDegreesPerRadian;
      if (degrees > 180.0) degrees -= 360.0;
      if (degrees <= -180.0) degrees += 360.0;
      t.degrees = degrees;
      break;
    }
    case BoxPart::None:
    case BoxPart::Pivot: break;
  }
  return t;
}

std::vector<PointMove> transformedMoves(const Polygon& points, const Polygon& in, const Polygon& out, bool tangents,
                                        const std::set<int>& selection, const SelectionTransform& transform, Vec2 pivot) {
  const int n = static_cast<int>(points.size());
  std::vector<PointMove> moves;
  for (int p : selection) {
    if (p < 0 || p >= n) continue;
    const std::size_t i = static_cast<std::size_t>(p);
    PointMove move{p, transformedPoint(transform, pivot, points[i])};
    if (tangents) {
      move.tangents = true;
      move.in = transformedOffset(transform, in[i]);
      move.out = transformedOffset(transform, out[i]);
    }
    moves.push_back(move);
  }
  return moves;
}

}  // namespace tutrace::app
