// Motion overlays of the viewport, both of the edited shape (what is exported), so an
// edit's effect on the motion shows at once: onion skins of the frames before (warm)
// and after (cool) the current one, fading with distance; and the trajectories of the
// selected points over a window of frames either side, the past part warm, the future
// part cool, a dot per frame and a larger one on each key.
#include <algorithm>
#include <set>

#include "editor/viewport_draw.h"
#include "editor/theme.h"
#include "tutrace/animated_shape.h"

namespace tutrace::app {

namespace {

constexpr float kMotionLine = 2.0f;  // px: visible at the fitted zoom of a 1080p plate

// 1 next to the current frame down to 0.35 at `count` frames away.
float fade(int distance, int count) {
  return count <= 1 ? 1.0f : 1.0f - 0.65f * static_cast<float>(distance - 1) / static_cast<float>(count - 1);
}

}  // namespace

void ViewportView::drawOnionSkin(ImDrawList* dl, const ViewSnapshot& shown) const {
  const AnimatedShape& shape = *shown.shape;
  if (shape.vertexCount() == 0) return;
  const int frame = shown.frame;
  // The farthest first, so the nearest skins are on top.
  for (int d = std::max(shown.layers.onion_before, shown.layers.onion_after); d >= 1; --d) {
    if (d <= shown.layers.onion_before && frame - d >= shape.first_frame)
      polyline(dl, view, shape.outline(frame - d), withAlpha(theme::kOnionPrev, fade(d, shown.layers.onion_before)),
               kMotionLine);
    if (d <= shown.layers.onion_after && frame + d <= shape.last_frame)
      polyline(dl, view, shape.outline(frame + d), withAlpha(theme::kOnionNext, fade(d, shown.layers.onion_after)),
               kMotionLine);
  }
}

void ViewportView::drawTrajectories(ImDrawList* dl, const ViewSnapshot& shown) const {
  const AnimatedShape& shape = *shown.shape;
  const int n = shape.vertexCount();
  if (n == 0) return;
  const int window = std::max(1, shown.layers.trajectory_frames);
  const int first = std::max(shape.first_frame, shown.frame - window);
  const int last = std::min(shape.last_frame, shown.frame + window);
  std::vector<Polygon> points;  // per frame of the window
  std::set<int> keys;
  for (int f = first; f <= last; ++f) points.push_back(shape.evaluate(f));
  for (const Keyframe& k : shape.keyframes) keys.insert(k.frame);
  const std::set<int>& selection = *shown.selection;
  const bool all = selection.empty();
  std::vector<ImVec2> past, future;
  for (int p = 0; p < n; ++p) {
    if (!all && !selection.count(p)) continue;
    past.clear();
    future.clear();
    for (int f = first; f <= last; ++f) {
      const ImVec2 s = view.toScreen(points[static_cast<std::size_t>(f - first)][static_cast<std::size_t>(p)]);
      if (f <= shown.frame) past.push_back(s);
      if (f >= shown.frame) future.push_back(s);
      const bool key = keys.count(f) > 0;
      const ImU32 dot = f < shown.frame ? theme::kOnionPrev : theme::kOnionNext;
      if (f != shown.frame) dl->AddCircleFilled(s, key ? 3.2f : (all ? 1.2f : 1.8f), withAlpha(dot, key ? 1.0f : 0.8f), 8);
    }
    const float width = all ? 1.0f : kMotionLine;
    dl->AddPolyline(past.data(), static_cast<int>(past.size()), withAlpha(theme::kOnionPrev, all ? 0.6f : 1.0f), 0, width);
    dl->AddPolyline(future.data(), static_cast<int>(future.size()), withAlpha(theme::kOnionNext, all ? 0.6f : 1.0f), 0,
                    width);
  }
}

}  // namespace tutrace::app
