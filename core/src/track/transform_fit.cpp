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

namespace {

// Solves the symmetric positive system a x = b of size n <= 6 by Gaussian elimination
// with partial pivoting; false when singular.
bool solve(double a[6][6], double b[6], int n, double x[6]) {
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (!(std::abs(a[pivot][col]) > 1e-12)) return false;
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    for (int r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      for (int c = col; c < n; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double v = b[r];
    for (int c = r + 1; c < n; ++c) v -= a[r][c] * x[c];
    x[r] = v / a[r][r];
  }
  return true;
}

}  // namespace

Affine2 alignToBoundary(TransformKind kind, const std::vector<Vec2>& source, Vec2 center, const BoundaryPath& target,
                        const SegmentGrid& grid, const Affine2& initial, int iterations, double scale_px) {
  if (kind == TransformKind::None || target.empty() || source.size() < 3) return initial;
  const int unknowns = kind == TransformKind::Affine ? 6 : 4;
  Affine2 map = initial;
  // Each point's nearest boundary point: found on the whole boundary first, then among
  // the edges around where it was (the map moves little once it is near).
  std::vector<int> edges(source.size());
  constexpr int kReach = 8;  // edges either way
  constexpr int kGlobalIterations = 1;  // the first move may be long
  for (int iteration = 0; iteration < iterations; ++iteration) {
    double a[6][6] = {}, b[6] = {};
    for (std::size_t k = 0; k < source.size(); ++k) {
      const Vec2 q = source[k];
      const Vec2 moved = map.apply(q, center);
      const BoundaryHit hit = iteration < kGlobalIterations ? target.nearest(grid, moved)
                                             : target.nearestOnEdges(moved, edges[k] - kReach, 2 * kReach + 1);
      edges[k] = hit.edge;
      const Vec2 z = hit.point, t = hit.tangent;
      const Vec2 normal{-t.y, t.x};
      const double residual = dot(normal, moved - z) / scale_px;
      const double w = 1.0 / (1.0 + residual * residual);
      // moved = center + L (q - center) + translate, linear in L's entries and translate.
      const Vec2 u = q - center;
      double row[6];
      if (unknowns == 4) {  // L = [a -b; b a]
        row[0] = normal.x * u.x + normal.y * u.y;
        row[1] = normal.y * u.x - normal.x * u.y;
        row[2] = normal.x, row[3] = normal.y;
      } else {  // L = [a c; b d] as Affine2
        row[0] = normal.x * u.x, row[1] = normal.y * u.x, row[2] = normal.x * u.y, row[3] = normal.y * u.y;
        row[4] = normal.x, row[5] = normal.y;
      }
      const double rhs = dot(normal, z - center);
      for (int i = 0; i < unknowns; ++i) {
        for (int j = 0; j < unknowns; ++j) a[i][j] += w * row[i] * row[j];
        b[i] += w * row[i] * rhs;
      }
    }
    double x[6];
    if (!solve(a, b, unknowns, x)) break;
    const Affine2 next = unknowns == 4 ? Affine2{x[0], x[1], -x[1], x[0], {x[2], x[3]}}
                                       : Affine2{x[0], x[1], x[2], x[3], {x[4], x[5]}};
    const double change = std::abs(next.a - map.a) + std::abs(next.b - map.b) + std::abs(next.c - map.c) +
                          std::abs(next.d - map.d) + std::abs(next.translate.x - map.translate.x) +
                          std::abs(next.translate.y - map.translate.y);
    map = next;
    if (change < 1e-7) break;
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

std::vector<Affine2> smoothTransforms(TransformKind kind, const std::vector<Affine2>& maps, double sigma) {
  const int frames = static_cast<int>(maps.size());
  if (kind == TransformKind::None || !(sigma > 0.0) || frames < 3) return maps;
  std::vector<TransformKey> keys(frames);
  for (int f = 0; f < frames; ++f) keys[f] = keyOf(kind, f, maps[f], f > 0 ? keys[f - 1].rotate : 0.0);
  const int reach = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<Affine2> smoothed(frames);
  for (int f = 0; f < frames; ++f) {
    double total = 0.0, rotate = 0.0, log_scale = 0.0;
    Affine2 sum{0, 0, 0, 0, {0, 0}};
    for (int g = std::max(0, f - reach); g <= std::min(frames - 1, f + reach); ++g) {
      const double w = std::exp(-0.5 * (g - f) * (g - f) / (sigma * sigma));
      total += w;
      rotate += w * keys[g].rotate;
      log_scale += w * std::log(std::max(keys[g].scale, 1e-12));
      sum = {sum.a + w * maps[g].a, sum.b + w * maps[g].b, sum.c + w * maps[g].c, sum.d + w * maps[g].d,
             sum.translate + w * maps[g].translate};
    }
    const Vec2 translate = (1.0 / total) * sum.translate;
    if (kind == TransformKind::Similarity) {
      const double radians = rotate / total * std::numbers::pi / 180.0, scale = std::exp(log_scale / total);
      const double c = scale * std::cos(radians), s = scale * std::sin(radians);
      smoothed[f] = {c, s, -s, c, translate};
    } else {
      smoothed[f] = {sum.a / total, sum.b / total, sum.c / total, sum.d / total, translate};
    }
  }
  return smoothed;
}

double localBending(const std::vector<Affine2>& maps, const AnimatedPolygon& image, Vec2 center) {
  const int frames = image.frame_count, n = image.vertex_count;
  if (frames < 3 || n == 0) return 0.0;
  double total = 0.0;
  std::vector<Vec2> before(n), here(n), after(n);
  for (int i = 0; i < n; ++i) {
    before[i] = maps[0].applyInverse(image.at(i, 0), center);
    here[i] = maps[1].applyInverse(image.at(i, 1), center);
  }
  for (int f = 1; f + 1 < frames; ++f) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      after[i] = maps[f + 1].applyInverse(image.at(i, f + 1), center);
      sum += norm(before[i] - 2.0 * here[i] + after[i]);
    }
    total += sum / n;
    std::swap(before, here);
    std::swap(here, after);
  }
  return total;
}

}  // namespace tutrace::detail
