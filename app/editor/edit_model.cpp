// Applying pins and keyframe edits to a pipeline result; pin remapping.
#include "editor/edit_model.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "tutrace/complex.h"

namespace tutrace::app {

int controlPointOf(const PipelineResult& result, int vertex) {
  if (!result.spatial) return -1;
  const auto& kept = result.spatial->kept;
  auto it = std::find(kept.begin(), kept.end(), vertex);
  return it == kept.end() ? -1 : static_cast<int>(it - kept.begin());
}

Vec2 pipelinePosition(const PipelineResult& result, int first_frame, int point, int frame) {
  const AnimatedPolygon& polygon = result.imagePoints();
  const int f = std::clamp(frame - first_frame, 0, polygon.frame_count - 1);
  return polygon.at(point, f);
}

namespace {

// Image positions (pins, the pipeline's fitted polygon) in the shape's own
// coordinates on `frame`: the inverse of its transform there.
Vec2 toLocal(const AnimatedShape& shape, int frame, Vec2 image) {
  if (shape.transform.isIdentity()) return image;
  return shape.transform.at(frame).applyInverse(image, shape.transform.center);
}

Keyframe& keyAt(AnimatedShape& shape, const PipelineResult& result, int first_frame, int frame) {
  auto it = std::lower_bound(shape.keyframes.begin(), shape.keyframes.end(), frame,
                             [](const Keyframe& k, int f) { return k.frame < f; });
  if (it != shape.keyframes.end() && it->frame == frame) return *it;
  const int f = std::clamp(frame - first_frame, 0, result.imagePoints().frame_count - 1);
  Polygon points = result.imagePoints().frame(f);
  for (Vec2& p : points) p = toLocal(shape, frame, p);
  return *shape.keyframes.insert(it, Keyframe{frame, std::move(points)});
}

}  // namespace

AnimatedShape composeShape(const PipelineResult& result, const MaskSequence& masks, const Project& project) {
  AnimatedShape shape = result.shape;
  if (!result.spatial || shape.keyframes.empty()) return shape;
  const int first = masks.first_frame;
  const int last = masks.lastFrame();
  std::vector<int> pinned_frames;
  for (int frame : project.added_keyframes)
    if (frame >= first && frame <= last) keyAt(shape, result, first, frame);
  for (const Pin& pin : project.pins) {
    if (pin.orphaned || pin.frame < first || pin.frame > last) continue;
    const int point = controlPointOf(result, pin.vertex);
    if (point < 0) continue;
    keyAt(shape, result, first, pin.frame).points[point] = toLocal(shape, pin.frame, pin.position);
    pinned_frames.push_back(pin.frame);
  }
  for (int frame : project.deleted_keyframes) {
    if (shape.keyframes.size() <= 1) break;
    if (std::find(pinned_frames.begin(), pinned_frames.end(), frame) != pinned_frames.end()) continue;
    std::erase_if(shape.keyframes, [&](const Keyframe& k) { return k.frame == frame; });
  }
  return shape;
}

std::vector<Pin> remapPins(const std::vector<Pin>& pins, const PipelineResult& result, int first_frame,
                           double radius) {
  std::vector<Pin> out = pins;
  if (!result.untangled || !result.complex) {
    for (Pin& pin : out) pin.orphaned = true;
    return out;
  }
  const AnimatedPolygon positions = cyclePositions(result.untangled->cycle, *result.complex);
  std::vector<std::pair<int, int>> taken;  // (frame, vertex) already claimed by a pin
  for (Pin& pin : out) {
    const int f = pin.frame - first_frame;
    pin.orphaned = true;
    if (f < 0 || f >= positions.frame_count) continue;
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int v = 0; v < positions.vertex_count; ++v) {  // ties: lowest index
      const double d2 = squaredNorm(positions.at(v, f) - pin.anchor);
      if (d2 <= radius * radius && d2 < best_d2) { best_d2 = d2; best = v; }
    }
    if (best < 0) continue;
    if (std::find(taken.begin(), taken.end(), std::pair{pin.frame, best}) != taken.end()) continue;
    taken.push_back({pin.frame, best});
    pin.vertex = best;
    pin.anchor = positions.at(best, f);
    pin.orphaned = false;
  }
  return out;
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

}  // namespace tutrace::app
