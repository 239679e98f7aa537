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

const char* curveKindName(CurveKind kind) { return kind == CurveKind::Bezier ? "bezier" : "polygon"; }

const char* shapeRoleName(ShapeRole role) { return role == ShapeRole::Hole ? "hole" : "fill"; }

void appendFlattenedSegment(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance, Polygon& out) {
  out.push_back(p0);
  // No handles: the segment is its chord, one edge. Cut into pieces, rounding would
  // bend it, and two folded back along one line (a spike) could cross.
  if (p1 == p0 && p2 == p3) return;
  // Cut into m pieces, the chord of each strays at most |B''|max / (8 m^2) from the
  // curve, and |B''| <= 6 max(|p0 - 2 p1 + p2|, |p1 - 2 p2 + p3|).
  const double second = 6.0 * std::max(norm(p0 - 2.0 * p1 + p2), norm(p1 - 2.0 * p2 + p3));
  const int pieces = std::clamp(static_cast<int>(std::ceil(std::sqrt(second / (8.0 * tolerance)))), 1, 4096);
  for (int k = 1; k < pieces; ++k) {
    const double t = static_cast<double>(k) / pieces, u = 1.0 - t;
    out.push_back(u * u * u * p0 + 3.0 * u * u * t * p1 + 3.0 * u * t * t * p2 + t * t * t * p3);
  }
}

Polygon flattenBezier(const Polygon& points, const Polygon& in, const Polygon& out, double tolerance) {
  const std::size_t n = points.size();
  if (n == 0 || in.size() != n || out.size() != n) return points;
  Polygon result;
  result.reserve(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p3 = points[(i + 1) % n];
    appendFlattenedSegment(points[i], points[i] + out[i], p3 + in[(i + 1) % n], p3, tolerance, result);
  }
  return result;
}

Polygon controlPolygon(const CurveFrame& curve) {
  const std::size_t n = curve.points.size();
  Polygon controls;
  controls.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    controls.push_back(curve.points[i] + curve.in[i]);
    controls.push_back(curve.points[i]);
    controls.push_back(curve.points[i] + curve.out[i]);
  }
  return controls;
}

CurveFrame curveFromControls(const Polygon& controls) {
  CurveFrame curve;
  const std::size_t n = controls.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = controls[3 * i + 1];
    curve.points.push_back(p);
    curve.in.push_back(controls[3 * i] - p);
    curve.out.push_back(controls[3 * i + 2] - p);
  }
  return curve;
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

bool AnimatedShape::hasKeyAt(int frame) const {
  return std::any_of(keyframes.begin(), keyframes.end(), [&](const Keyframe& k) { return k.frame == frame; });
}

CurveFrame AnimatedShape::evaluateCurveLocal(double frame) const {
  CurveFrame curve;
  curve.points = evaluateLocal(frame);
  if (!isBezier() || keyframes.empty()) return curve;
  const Keyframe *a = nullptr, *b = nullptr;
  double t = 0.0;
  bracket(keyframes, frame, a, b, t);
  const std::size_t n = curve.points.size();
  if (a->in.size() < n || a->out.size() < n || b->in.size() < n || b->out.size() < n) {
    curve.in.assign(n, Vec2{});
    curve.out.assign(n, Vec2{});
    return curve;
  }
  curve.in.resize(n);
  curve.out.resize(n);
  const bool exact = a == b || t == 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    curve.in[i] = exact ? a->in[i] : lerp(a->in[i], b->in[i], t);
    curve.out[i] = exact ? a->out[i] : lerp(a->out[i], b->out[i], t);
  }
  return curve;
}

CurveFrame AnimatedShape::evaluateCurve(double frame) const {
  CurveFrame curve = evaluateCurveLocal(frame);
  if (transform.isIdentity()) return curve;
  const Affine2 map = transform.at(frame);
  for (Vec2& p : curve.points) p = map.apply(p, transform.center);
  auto linear = [&](Vec2 v) { return Vec2{map.a * v.x + map.c * v.y, map.b * v.x + map.d * v.y}; };
  for (Vec2& v : curve.in) v = linear(v);
  for (Vec2& v : curve.out) v = linear(v);
  return curve;
}

Polygon AnimatedShape::outline(double frame) const {
  if (!isBezier()) return evaluate(frame);
  const CurveFrame curve = evaluateCurve(frame);
  return flattenBezier(curve.points, curve.in, curve.out);
}

Polygon AnimatedShape::evaluate(double frame) const {
  Polygon result = evaluateLocal(frame);
  if (transform.isIdentity()) return result;
  const Affine2 map = transform.at(frame);
  for (Vec2& p : result) p = map.apply(p, transform.center);
  return result;
}

}  // namespace tutrace
