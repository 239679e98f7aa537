#include "track/transform_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tutrace::detail {

Affine2 fitTransform(TransformKind kind, const Vec2* from, const Vec2* to, const double* weights, int count, Vec2 center) {
  if (kind == TransformKind::None || count < (kind == TransformKind::Affine ? 3 : 2)) return {};
  double total = 0.0;
  Vec2 mean_from{0, 0}, mean_to{0, 0};
  for (int i = 0; i < count; ++i) {
    const double w = weights ? weights[i] : 1.0;
    total += w;
    mean_from = mean_from + w * (from[i] - center);
    mean_to = mean_to + w * (to[i] - center);
  }
  if (!(total > 0.0)) return {};
  mean_from = (1.0 / total) * mean_from;
  mean_to = (1.0 / total) * mean_to;
  // Second moments of the centred sets.
  double uu = 0.0, uxx = 0.0, uxy = 0.0, uyy = 0.0, dot_uv = 0.0, cross_uv = 0.0;
  double vxux = 0.0, vxuy = 0.0, vyux = 0.0, vyuy = 0.0;
  for (int i = 0; i < count; ++i) {
    const double w = weights ? weights[i] : 1.0;
    const Vec2 u = from[i] - center - mean_from, v = to[i] - center - mean_to;
    uu += w * squaredNorm(u);
    uxx += w * u.x * u.x, uxy += w * u.x * u.y, uyy += w * u.y * u.y;
    dot_uv += w * dot(u, v), cross_uv += w * cross(u, v);
    vxux += w * v.x * u.x, vxuy += w * v.x * u.y, vyux += w * v.y * u.x, vyuy += w * v.y * u.y;
  }
  Affine2 map;
  if (kind == TransformKind::Similarity) {
    if (!(uu > 1e-12)) return {};
    const double a = dot_uv / uu, b = cross_uv / uu;
    map = {a, b, -b, a, {}};
  } else {
    // M = (sum v u^T) (sum u u^T)^-1.
    const double det = uxx * uyy - uxy * uxy;
    if (!(std::abs(det) > 1e-12 * (uxx * uyy + 1e-300))) return {};
    const double i00 = uyy / det, i01 = -uxy / det, i11 = uxx / det;
    map = {vxux * i00 + vxuy * i01, vyux * i00 + vyuy * i01, vxux * i01 + vxuy * i11, vyux * i01 + vyuy * i11, {}};
  }
  // t = mean_to - M mean_from (both about the centre).
  map.translate = mean_to - Vec2{map.a * mean_from.x + map.c * mean_from.y, map.b * mean_from.x + map.d * mean_from.y};
  return map;
}

Affine2 fitTransformRobust(TransformKind kind, const Vec2* from, const Vec2* to, int count, Vec2 center, double scale_px) {
  Affine2 map = fitTransform(kind, from, to, nullptr, count, center);
  std::vector<double> weights(static_cast<std::size_t>(count));
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < count; ++i) {
      const double r = distance(map.apply(from[i], center), to[i]) / scale_px;
      weights[i] = 1.0 / (1.0 + r * r);  // Cauchy weights
    }
    map = fitTransform(kind, from, to, weights.data(), count, center);
  }
  return map;
}

TransformKey keyOf(TransformKind kind, int frame, const Affine2& map, double previous_rotate) {
  TransformKey key;
  key.frame = frame;
  key.translate = map.translate;
  if (kind == TransformKind::Affine) {
    key.linear = map;
    key.linear.translate = {};
  }
  // Rotation and scale of the similarity part (for affine, informative only).
  double rotate = std::atan2(map.b - map.c, map.a + map.d) * 180.0 / std::numbers::pi;
  rotate += 360.0 * std::round((previous_rotate - rotate) / 360.0);
  key.rotate = rotate;
  key.scale = std::sqrt(std::max(0.0, map.determinant()));
  return key;
}

namespace {

// The track between keys a and b (indices into maps) at frame f, as TransformTrack::at.
Affine2 between(TransformKind kind, const TransformKey& a, const TransformKey& b, int f) {
  TransformTrack pair;
  pair.kind = kind;
  pair.keyframes = {a, b};
  return pair.at(f);
}

}  // namespace

TransformTrack keyTransformTrack(TransformKind kind, Vec2 center, const std::vector<Affine2>& maps,
                                 const std::vector<std::vector<Vec2>>& local_points, double tolerance) {
  TransformTrack track;
  track.kind = kind;
  track.center = center;
  const int frames = static_cast<int>(maps.size());
  if (kind == TransformKind::None || frames == 0) return track;
  std::vector<TransformKey> every(frames);
  for (int f = 0; f < frames; ++f) every[f] = keyOf(kind, f, maps[f], f > 0 ? every[f - 1].rotate : 0.0);
  auto deviation = [&](int a, int b, int f) {
    const Affine2 m = between(kind, every[a], every[b], f);
    double worst = 0.0;
    for (Vec2 q : local_points[f]) worst = std::max(worst, distance(m.apply(q, center), maps[f].apply(q, center)));
    return worst;
  };
  std::vector<char> is_key(frames, 0);
  is_key[0] = is_key[frames - 1] = 1;
  std::vector<std::pair<int, int>> todo{{0, frames - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    int worst_frame = -1;
    double worst = tolerance;
    for (int f = a + 1; f < b; ++f) {
      const double d = deviation(a, b, f);
      if (d > worst) worst = d, worst_frame = f;
    }
    if (worst_frame < 0) continue;
    is_key[worst_frame] = 1;
    todo.push_back({a, worst_frame});
    todo.push_back({worst_frame, b});
  }
  for (int f = 0; f < frames; ++f)
    if (is_key[f]) track.keyframes.push_back(every[f]);
  return track;
}

}  // namespace tutrace::detail
