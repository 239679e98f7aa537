// Applying pins and keyframe edits to a pipeline result; pin remapping.
#include "editor/edit_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "editor/point_edits.h"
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

namespace {

// The parameters of the points inserted on each pipeline point's edge, ascending, with
// their indices in edits.inserted_points ([controlPointCount]; none on a deleted point).
std::vector<std::vector<std::pair<double, int>>> insertionsByEdge(const PipelineResult& result, const ShapeEdits& edits,
                                                                  const std::vector<int>& deleted) {
  std::vector<std::vector<std::pair<double, int>>> on(static_cast<std::size_t>(controlPointCount(result)));
  for (std::size_t i = 0; i < edits.inserted_points.size(); ++i) {
    const PointInsertion& insertion = edits.inserted_points[i];
    const int point = insertion.orphaned ? -1 : controlPointOf(result, insertion.vertex);
    if (point < 0 || std::binary_search(deleted.begin(), deleted.end(), point)) continue;
    if (!(insertion.t > 0.0 && insertion.t < 1.0)) continue;
    auto& list = on[static_cast<std::size_t>(point)];
    if (std::none_of(list.begin(), list.end(), [&](const auto& e) { return e.first == insertion.t; }))
      list.push_back({insertion.t, static_cast<int>(i)});
  }
  for (auto& list : on) std::sort(list.begin(), list.end());
  return on;
}

}  // namespace

std::vector<ShownPoint> shownPoints(const PipelineResult& result, const ShapeEdits& edits) {
  const std::vector<int> deleted = deletedPoints(result, edits);
  const auto inserted = insertionsByEdge(result, edits, deleted);
  std::vector<ShownPoint> shown;
  for (int p = 0; p < controlPointCount(result); ++p) {
    if (std::binary_search(deleted.begin(), deleted.end(), p)) continue;
    shown.push_back({p, -1, 0.0});
    for (const auto& [t, index] : inserted[static_cast<std::size_t>(p)]) shown.push_back({-1, index, t});
  }
  return shown;
}

int pipelinePointOf(const PipelineResult& result, const ShapeEdits& edits, int shown) {
  if (shown < 0) return -1;
  if (edits.inserted_points.empty()) {
    int point = shown;
    for (int deleted : deletedPoints(result, edits))  // ascending: each one at or before shifts it on
      if (deleted <= point) ++point;
    return point < controlPointCount(result) ? point : -1;
  }
  const std::vector<ShownPoint> list = shownPoints(result, edits);
  return shown < static_cast<int>(list.size()) ? list[static_cast<std::size_t>(shown)].point : -1;
}

int shownPointOf(const PipelineResult& result, const ShapeEdits& edits, int point) {
  if (point < 0 || point >= controlPointCount(result)) return -1;
  if (!edits.inserted_points.empty()) {
    const std::vector<ShownPoint> list = shownPoints(result, edits);
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].point == point) return static_cast<int>(i);
    return -1;
  }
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
  for (const PointInsertion& insertion : edits.inserted_points)
    for (const InsertedPin& pin : insertion.pins)
      if (pin.frame >= first && pin.frame <= last) keyAt(shape, result, first, pin.frame);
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
  if (controlPointCount(result) != n) return shape;
  const std::vector<int> deleted = deletedPoints(result, edits);
  if (!deleted.empty()) {
    for (Keyframe& key : shape.keyframes) removePoints(key, deleted);
    // From the last, so earlier indices stay valid.
    for (auto it = deleted.rbegin(); it != deleted.rend(); ++it)
      if (*it < static_cast<int>(shape.corner.size())) shape.corner.erase(shape.corner.begin() + *it);
  }
  if (edits.inserted_points.empty()) return shape;
  // Each edge's points from the last edge back, so the earlier edges keep their indices.
  const auto inserted = insertionsByEdge(result, edits, deleted);
  for (int p = n - 1; p >= 0; --p) {
    const auto& on = inserted[static_cast<std::size_t>(p)];
    if (on.empty()) continue;
    // p's index in the keys: the points kept before it (the edges before it have none inserted yet).
    const int edge = p - static_cast<int>(std::lower_bound(deleted.begin(), deleted.end(), p) - deleted.begin());
    std::vector<double> ts;
    for (const auto& entry : on) ts.push_back(entry.first);
    for (Keyframe& key : shape.keyframes) insertOnEdge(key, edge, ts);
    if (shape.isBezier()) shape.corner.insert(shape.corner.begin() + edge + 1, ts.size(), 0);
  }
  // Where the artist moved inserted points, over the split.
  const std::vector<ShownPoint> shown = shownPoints(result, edits);
  for (std::size_t s = 0; s < shown.size(); ++s) {
    if (shown[s].insertion < 0) continue;
    for (const InsertedPin& pin : edits.inserted_points[static_cast<std::size_t>(shown[s].insertion)].pins) {
      auto key = std::find_if(shape.keyframes.begin(), shape.keyframes.end(), [&](const Keyframe& k) { return k.frame == pin.frame; });
      if (key == shape.keyframes.end() || s >= key->points.size()) continue;
      key->points[s] = toLocal(shape, pin.frame, pin.position);
      if (pin.tangents && key->in.size() == key->points.size() && key->out.size() == key->points.size()) {
        key->in[s] = toLocalOffset(shape, pin.frame, pin.in);
        key->out[s] = toLocalOffset(shape, pin.frame, pin.out);
      }
    }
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

std::vector<PointInsertion> remapInsertions(const std::vector<PointInsertion>& insertions,
                                            const PipelineResult& result, int first_frame, double radius) {
  return remapEdits(insertions, result, first_frame, radius);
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

double rippleWeight(const RippleRange& range, int frame) {
  const int beyond = frame < range.from ? range.from - frame : frame > range.to ? frame - range.to : 0;
  return std::max(0.0, 1.0 - static_cast<double>(beyond) / (std::max(range.falloff, 0) + 1));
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
