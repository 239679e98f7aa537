#include "tutrace/animated_shape.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tutrace {

const char* transformKindName(TransformKind kind) {
  switch (kind) {
    case TransformKind::None: return "none";
    case TransformKind::Similarity: return "similarity";
    case TransformKind::Affine: return "affine";
  }
  return "?";
}

Vec2 Affine2::applyInverse(Vec2 image, Vec2 center) const {
  const double det = determinant();
  const Vec2 q = image - center - translate;
  if (det == 0.0 || !std::isfinite(det)) return q + center;
  return Vec2{(d * q.x - c * q.y) / det, (-b * q.x + a * q.y) / det} + center;
}

Affine2 TransformKey::similarityMatrix() const {
  const double radians = rotate * std::numbers::pi / 180.0;
  const double cs = scale * std::cos(radians), sn = scale * std::sin(radians);
  return Affine2{cs, sn, -sn, cs, translate};
}

namespace {

// The two keys around `frame` and the weight of the second, for key lists sorted by
// frame: held (t = 0 on one key) outside them.
template <class Key>
void bracket(const std::vector<Key>& keys, double frame, const Key*& a, const Key*& b, double& t) {
  if (frame <= keys.front().frame) {
    a = b = &keys.front();
    t = 0.0;
    return;
  }
  if (frame >= keys.back().frame) {
    a = b = &keys.back();
    t = 0.0;
    return;
  }
  // First key strictly after `frame`; its predecessor is at or before it.
  auto next = std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const Key& k) { return f < k.frame; });
  b = &*next;
  a = &*(next - 1);
  t = (frame - a->frame) / static_cast<double>(b->frame - a->frame);
}

double mix(double a, double b, double t) { return a + t * (b - a); }

}  // namespace

Affine2 TransformTrack::at(double frame) const {
  if (isIdentity()) return {};
  const TransformKey *a = nullptr, *b = nullptr;
  double t = 0.0;
  bracket(keyframes, frame, a, b, t);
  if (kind == TransformKind::Affine) {
    return Affine2{mix(a->linear.a, b->linear.a, t), mix(a->linear.b, b->linear.b, t),
                   mix(a->linear.c, b->linear.c, t), mix(a->linear.d, b->linear.d, t),
                   lerp(a->translate, b->translate, t)};
  }
  TransformKey key;
  key.translate = lerp(a->translate, b->translate, t);
  key.rotate = mix(a->rotate, b->rotate, t);
  key.scale = mix(a->scale, b->scale, t);
  return key.similarityMatrix();
}

Polygon AnimatedShape::evaluateLocal(double frame) const {
  if (keyframes.empty()) return {};
  const Keyframe *a = nullptr, *b = nullptr;
  double t = 0.0;
  bracket(keyframes, frame, a, b, t);
  // On a key its own points, exactly (and whatever the next key holds).
  if (a == b || t == 0.0) return a->points;
  Polygon result(std::min(a->points.size(), b->points.size()));
  for (std::size_t i = 0; i < result.size(); ++i) result[i] = lerp(a->points[i], b->points[i], t);
  return result;
}

Polygon AnimatedShape::evaluate(double frame) const {
  Polygon result = evaluateLocal(frame);
  if (transform.isIdentity()) return result;
  const Affine2 map = transform.at(frame);
  for (Vec2& p : result) p = map.apply(p, transform.center);
  return result;
}

}  // namespace tutrace
