#include "tutrace/animated_shape.h"

#include <algorithm>

namespace tutrace {

Polygon AnimatedShape::evaluate(double frame) const {
  if (keyframes.empty()) return {};
  if (frame <= keyframes.front().frame) return keyframes.front().points;
  if (frame >= keyframes.back().frame) return keyframes.back().points;
  // First key strictly after `frame`; its predecessor is at or before it.
  auto next = std::upper_bound(keyframes.begin(), keyframes.end(), frame,
                               [](double f, const Keyframe& k) { return f < k.frame; });
  const Keyframe& b = *next;
  const Keyframe& a = *(next - 1);
  const double t = (frame - a.frame) / static_cast<double>(b.frame - a.frame);
  Polygon result(a.points.size());
  for (std::size_t i = 0; i < result.size(); ++i) result[i] = lerp(a.points[i], b.points[i], t);
  return result;
}

}  // namespace tutrace
