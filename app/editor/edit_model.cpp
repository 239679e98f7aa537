// Applying pins and keyframe edits to a pipeline result; pin remapping.
#include "editor/edit_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "tutrace/complex.h"

namespace tutrace::app {

int controlPointCount(const PipelineResult& result) {
  if (result.curves) return static_cast<int>(result.curves->anchors.size());
  return result.spatial ? static_cast<int>(result.spatial->kept.size()) : 0;
}

int trackedVertexOf(const PipelineResult& result, int point) {
  if (point < 0 || point >= controlPointCount(result)) return -1;
  return result.curves ? result.curves->anchors[static_cast<std::size_t>(point)] : point;
}

int animatedVertexOf(const PipelineResult& result, int point) {
  const int tracked = trackedVertexOf(result, point);
  return tracked < 0 ? -1 : result.spatial->kept[static_cast<std::size_t>(tracked)];
}

int controlPointOf(const PipelineResult& result, int vertex) {
  if (!result.spatial) return -1;
  const auto& kept = result.spatial->kept;
  auto it = std::find(kept.begin(), kept.end(), vertex);
  if (it == kept.end()) return -1;
  const int tracked = static_cast<int>(it - kept.begin());
  if (!result.curves) return tracked;
  const auto& anchors = result.curves->anchors;  // ascending
  auto anchor = std::lower_bound(anchors.begin(), anchors.end(), tracked);
  return anchor == anchors.end() || *anchor != tracked ? -1 : static_cast<int>(anchor - anchors.begin());
}

namespace {

// The pipeline's control points deleted by `edits`, ascending; none when fewer than 3 would stay.
std::vector<int> deletedPoints(const PipelineResult& result, const ShapeEdits& edits) {
  std::vector<int> points;
  for (const PointDeletion& d : edits.deleted_points) {
    const int point = d.orphaned ? -1 : controlPointOf(result, d.vertex);
    if (point >= 0) points.push_back(point);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (controlPointCount(result) - static_cast<int>(points.size()) < 3) points.clear();
  return points;
}

}  // namespace

int pipelinePointOf(const PipelineResult& result, const ShapeEdits& edits, int shown) {
  if (shown < 0) return -1;
  int point = shown;
  for (int deleted : deletedPoints(result, edits))  // ascending: each one at or before shifts it on
    if (deleted <= point) ++point;
  return point < controlPointCount(result) ? point : -1;
}

int shownPointOf(const PipelineResult& result, const ShapeEdits& edits, int point) {
  if (point < 0 || point >= controlPointCount(result)) return -1;
  int shown = point;
  for (int deleted : deletedPoints(result, edits)) {
    if (deleted == point) return -1;
    if (deleted < point) --shown;
  }
  return shown;
}

Vec2 pipelinePosition(const PipelineResult& result, int first_frame, int point, int frame) {
  const AnimatedPolygon& polygon = result.imagePoints();
  const int f = std::clamp(frame - first_frame, 0, polygon.frame_count - 1);
  return polygon.at(trackedVertexOf(result, point), f);
}

namespace {

// Image positions (pins, the pipeline's fitted polygon) in the shape's own
// coordinates on `frame`: the inverse of its transform there.
// The inverse map rounds, so its result is nudged by a few ulps where one maps back to
// exactly `image`: a pinned point is drawn exactly where the artist put it.
Vec2 toLocal(const AnimatedShape& shape, int frame, Vec2 image) {
  if (shape.transform.isIdentity()) return image;
  const Affine2 map = shape.transform.at(frame);
  const Vec2 center = shape.transform.center, local = map.applyInverse(image, center);
  if (map.apply(local, center) == image) return local;
  constexpr int kUlps = 2;
  auto step = [](double v, int ulps) {
    for (; ulps > 0; --ulps) v = std::nextafter(v, std::numeric_limits<double>::infinity());
    for (; ulps < 0; ++ulps) v = std::nextafter(v, -std::numeric_limits<double>::infinity());
    return v;
  };
  for (int dy = -kUlps; dy <= kUlps; ++dy)
    for (int dx = -kUlps; dx <= kUlps; ++dx) {
      const Vec2 nudged{step(local.x, dx), step(local.y, dy)};
      if (map.apply(nudged, center) == image) return nudged;
    }
  return local;
}

// An image-space offset (a pin's tangent) through the inverse of the transform's linear part.
Vec2 toLocalOffset(const AnimatedShape& shape, int frame, Vec2 offset) {
  if (shape.transform.isIdentity()) return offset;
  const Affine2 map = shape.transform.at(frame);
  const double det = map.determinant();
  if (det == 0.0 || !std::isfinite(det)) return offset;
  return {(map.d * offset.x - map.c * offset.y) / det, (-map.b * offset.x + map.a * offset.y) / det};
}

// The key on `frame`, inserted when missing: the pipeline's positions there, and on a
// Bezier shape the pipeline shape's tangents there (it keys tangents, not frames).
Keyframe& keyAt(AnimatedShape& shape, const PipelineResult& result, int first_frame, int frame) {
  auto it = std::lower_bound(shape.keyframes.begin(), shape.keyframes.end(), frame,
                             [](const Keyframe& k, int f) { return k.frame < f; });
  if (it != shape.keyframes.end() && it->frame == frame) return *it;
  Keyframe key{frame, {}};
  const int n = shape.vertexCount();
  if (controlPointCount(result) == n) {
    key.points.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) key.points[i] = toLocal(shape, frame, pipelinePosition(result, first_frame, i, frame));
  } else {
    key.points = result.shape.evaluateLocal(frame);
  }
  if (shape.isBezier()) {
    CurveFrame curve = result.shape.evaluateCurveLocal(frame);
    key.in = std::move(curve.in);
    key.out = std::move(curve.out);
  }
  return *shape.keyframes.insert(it, std::move(key));
}

// Edits found by anchor: pins and corner edits.
template <class Edit>
std::vector<Edit> remapEdits(const std::vector<Edit>& edits, const PipelineResult& result, int first_frame,
                             double radius) {
  std::vector<Edit> out = edits;
  if (!result.untangled || !result.complex) {
    for (Edit& edit : out) edit.orphaned = true;
    return out;
  }
  const AnimatedPolygon positions = cyclePositions(result.untangled->cycle, *result.complex);
  std::vector<std::pair<int, int>> taken;  // (frame, vertex) already claimed by an edit
  for (Edit& edit : out) {
    const int f = edit.frame - first_frame;
    edit.orphaned = true;
    if (f < 0 || f >= positions.frame_count) continue;
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int v = 0; v < positions.vertex_count; ++v) {  // ties: lowest index
      const double d2 = squaredNorm(positions.at(v, f) - edit.anchor);
      if (d2 <= radius * radius && d2 < best_d2) { best_d2 = d2; best = v; }
    }
    if (best < 0) continue;
    if (std::find(taken.begin(), taken.end(), std::pair{edit.frame, best}) != taken.end()) continue;
    taken.push_back({edit.frame, best});
    edit.vertex = best;
    edit.anchor = positions.at(best, f);
    edit.orphaned = false;
  }
  return out;
}

}  // namespace

AnimatedShape composeShape(const PipelineResult& result, const MaskSequence& masks, const ShapeEdits& edits) {
  AnimatedShape shape = result.shape;
  if (!result.spatial || shape.keyframes.empty()) return shape;
  const int first = masks.first_frame;
  const int last = masks.lastFrame();
  const int n = shape.vertexCount();
  std::vector<int> pinned_frames;
  for (int frame : edits.added_keyframes)
    if (frame >= first && frame <= last) keyAt(shape, result, first, frame);
  for (const Pin& pin : edits.pins) {
    if (pin.orphaned || pin.frame < first || pin.frame > last) continue;
    const int point = controlPointOf(result, pin.vertex);
    if (point < 0 || point >= n) continue;
    Keyframe& key = keyAt(shape, result, first, pin.frame);
    key.points[point] = toLocal(shape, pin.frame, pin.position);
    if (pin.tangents && shape.isBezier() && static_cast<int>(key.in.size()) == n && static_cast<int>(key.out.size()) == n) {
      key.in[point] = toLocalOffset(shape, pin.frame, pin.in);
      key.out[point] = toLocalOffset(shape, pin.frame, pin.out);
    }
    pinned_frames.push_back(pin.frame);
  }
  for (int frame : edits.deleted_keyframes) {
    if (shape.keyframes.size() <= 1) break;
    if (std::find(pinned_frames.begin(), pinned_frames.end(), frame) != pinned_frames.end()) continue;
    std::erase_if(shape.keyframes, [&](const Keyframe& k) { return k.frame == frame; });
  }
  if (shape.isBezier()) {
    shape.corner.resize(static_cast<std::size_t>(n), 0);
    for (const CornerEdit& edit : edits.corners) {
      const int point = controlPointOf(result, edit.vertex);
      if (!edit.orphaned && point >= 0 && point < n) shape.corner[static_cast<std::size_t>(point)] = edit.corner;
    }
  }
  const std::vector<int> deleted = controlPointCount(result) == n ? deletedPoints(result, edits) : std::vector<int>{};
  if (!deleted.empty()) {
    // From the last, so earlier indices stay valid; a Bezier anchor goes with its tangents.
    auto erase = [&](auto& list) {
      for (auto it = deleted.rbegin(); it != deleted.rend(); ++it)
        if (*it < static_cast<int>(list.size())) list.erase(list.begin() + *it);
    };
    for (Keyframe& key : shape.keyframes) {
      erase(key.points);
      erase(key.in);
      erase(key.out);
    }
    erase(shape.corner);
  }
  return shape;
}

std::vector<Pin> remapPins(const std::vector<Pin>& pins, const PipelineResult& result, int first_frame,
                           double radius) {
  return remapEdits(pins, result, first_frame, radius);
}

std::vector<CornerEdit> remapCorners(const std::vector<CornerEdit>& corners, const PipelineResult& result,
                                     int first_frame, double radius) {
  return remapEdits(corners, result, first_frame, radius);
}

std::vector<PointDeletion> remapDeletions(const std::vector<PointDeletion>& deletions, const PipelineResult& result,
                                          int first_frame, double radius) {
  return remapEdits(deletions, result, first_frame, radius);
}

namespace {

Vec2 direction(Vec2 v) {
  const double length = norm(v);
  return length > 0.0 ? (1.0 / length) * v : Vec2{};
}

}  // namespace

Tangents alignedTangents(Tangents t) {
  const Vec2 axis = direction(direction(t.out) - direction(t.in));
  if (axis.x == 0.0 && axis.y == 0.0) return t;  // both zero, or both one way: no bisector to take
  return {-norm(t.in) * axis, norm(t.out) * axis};
}

Tangents draggedTangents(Tangents before, bool out_side, Vec2 tangent, bool smooth) {
  Tangents t = before;
  (out_side ? t.out : t.in) = tangent;
  const Vec2 along = direction(tangent);
  if (smooth && (along.x != 0.0 || along.y != 0.0)) {
    Vec2& other = out_side ? t.in : t.out;
    other = -norm(other) * along;
  }
  return t;
}

Vec2 transformedOffset(const SelectionTransform& t, Vec2 v) {
  const double radians = t.degrees * (3.14159265358979323846 / 180.0);
  // y points down in image space: a positive angle turns counter-clockwise on screen.
  const double c = std::cos(radians), s = std::sin(radians);
  return {t.scale * (c * v.x + s * v.y), t.scale * (-s * v.x + c * v.y)};
}

Vec2 transformedPoint(const SelectionTransform& t, Vec2 pivot, Vec2 point) {
  return pivot + transformedOffset(t, point - pivot) + t.offset;
}

double remapRadius(const PipelineParams& params) { return std::max(2.0, 0.5 * params.contour.d_max); }

}  // namespace tutrace::app

namespace tutrace::app {

std::vector<int> nonOneToOneCounts(const TutraceComplex& complex) {
  std::vector<int> counts(static_cast<std::size_t>(std::max(0, complex.frameCount() - 1)), 0);
  for (int f = 0; f + 1 < complex.frameCount(); ++f) {
    for (int i = 0; i < complex.cycleSize(f); ++i) counts[f] += complex.outDegree(f, i) != 1;
    for (int in : complex.inDegrees(f)) counts[f] += in != 1;
  }
  return counts;
}

std::vector<char> attentionPairs(const std::vector<int>& counts) {
  std::vector<char> flagged(counts.size(), 0);
  if (counts.empty()) return flagged;
  std::vector<int> sorted = counts;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const int median = sorted[sorted.size() / 2];
  for (std::size_t g = 0; g < counts.size(); ++g) flagged[g] = counts[g] > 2 * median && counts[g] >= median + 2;
  return flagged;
}

std::string keyReadout(const AnimatedShape& shape, int frame) {
  const int count = shape.keyframeCount();
  std::string text = std::to_string(count) + (count == 1 ? " key" : " keys");
  if (count == 0) return text;
  const auto after = std::upper_bound(shape.keyframes.begin(), shape.keyframes.end(), frame,
                                      [](int f, const Keyframe& k) { return f < k.frame; });
  const int before = static_cast<int>(after - shape.keyframes.begin());  // keys at or before `frame`
  if (before == 0) return text + ", before key 1";
  if (shape.keyframes[static_cast<std::size_t>(before - 1)].frame == frame)
    return text + ", key " + std::to_string(before) + " of " + std::to_string(count);
  return text + ", after key " + std::to_string(before);
}

}  // namespace tutrace::app
