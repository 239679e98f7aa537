// Stage 2, contour matching: rigid ICP between consecutive contours, then
// normal-checked nearest-neighbour matches in both directions.
#include "tutrace/matching.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "match/knn.h"

namespace tutrace {

// One arithmetic for both (PreparedTransform's), so per-vertex loops may use either.
Vec2 RigidTransform::rotate(Vec2 v) const { return PreparedTransform(*this).rotate(v); }

Vec2 RigidTransform::apply(Vec2 p) const { return PreparedTransform(*this).apply(p); }

RigidTransform RigidTransform::inverse() const {
  // x = R(-angle) (x' - t) / scale
  RigidTransform inv;
  inv.angle = -angle;
  inv.scale = 1.0 / scale;
  inv.translation = -inv.scale * inv.rotate(translation);
  return inv;
}

namespace {

// Centroid of the contour as a uniform wire (each edge weighted by its length),
// i.e. each vertex weighted by half its two adjacent edges. Unlike the plain vertex
// mean it does not drift towards densely sampled parts, so two samplings of the
// same outline get the same centroid. Falls back to the vertex mean when the
// perimeter is zero.
Vec2 arcLengthCentroid(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  Vec2 weighted, mean;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % n];
    const double len = distance(a, b);
    weighted = weighted + len * 0.5 * (a + b);
    total += len;
    mean = mean + a;
  }
  if (total > 0.0) return (1.0 / total) * weighted;
  return (1.0 / static_cast<double>(n)) * mean;
}

struct Pair {
  int source = 0;
  Vec2 target;  // closest point on the target contour
  double squared_distance = 0.0;
};

// The two edges at a contour vertex, as vectors from it (to the previous and to the
// next vertex) with their squared lengths. Constant over the ICP iterations: computed
// once per registration.
struct VertexEdges {
  Vec2 to_previous, to_next;
  double previous_len2, next_len2;
};

std::vector<VertexEdges> vertexEdges(const Polygon& polygon) {
  const int n = static_cast<int>(polygon.size());
  std::vector<VertexEdges> edges(n);
  for (int j = 0; j < n; ++j) {
    const Vec2 v = polygon[j];
    VertexEdges& e = edges[j];
    e.to_previous = polygon[j > 0 ? j - 1 : n - 1] - v;
    e.to_next = polygon[j + 1 < n ? j + 1 : 0] - v;
    e.previous_len2 = squaredNorm(e.to_previous);
    e.next_len2 = squaredNorm(e.to_next);
  }
  return edges;
}

// A point of the target contour with its squared distance to the query.
struct ClosestPoint {
  Vec2 point;
  double squared_distance;
};

// Closest point to p on the two target edges around vertex v (the nearest vertex).
// Pairing with vertices alone biases the fit: two samplings of the same outline
// that are offset along it by a fraction of the spacing look like a small rotation
// (about 0.4 deg for a 0.5 px spacing shifted by 0.37 of a step on a 60 px shape),
// a fixed point ICP cannot leave. The closest point on the curve (as in Besl and
// McKay) has no such bias. Edges not adjacent to the nearest vertex are ignored:
// the difference is negligible on dense contours. The squared distance comes along:
// squaredNorm(p - q) is squaredNorm(q - p) bit for bit (negation is exact).
ClosestPoint closestOnAdjacentEdges(Vec2 v, const VertexEdges& edges, Vec2 p) {
  ClosestPoint best{v, squaredNorm(p - v)};
  const Vec2 from_v = p - v;
  auto tryEdge = [&](Vec2 e, double len2) {
    const double along = dot(from_v, e);
    // Projected at or before v (or NaN): the closest point is v, not nearer than
    // best. Skipping those edges saves a division and changes nothing.
    if (len2 <= 0.0 || !(along > 0.0)) return;
    const double t = std::min(along / len2, 1.0);  // = std::clamp(along / len2, 0.0, 1.0) here
    const Vec2 q = v + t * e;
    const double d2 = squaredNorm(p - q);
    if (d2 < best.squared_distance) best = {q, d2};
  };
  tryEdge(edges.to_previous, edges.previous_len2);
  tryEdge(edges.to_next, edges.next_len2);
  return best;
}

// A transform with its sin and cos (PreparedTransform): an ICP iteration applies each
// of its transforms several times, and computes their sin and cos once.
struct Pose {
  RigidTransform transform;
  PreparedTransform fast;
};
Pose prepare(const RigidTransform& t) { return {t, PreparedTransform(t)}; }

// Closed-form least-squares fit of target ~ scale * R * source + t over `pairs`
// (2-D Procrustes / Umeyama). The angle comes from atan2 of the summed cross and dot
// products of the centred pairs, so the result is always a proper rotation, never a
// reflection. The scale is solved only when `similarity`; otherwise it stays 1.
Pose solveProcrustes(const Polygon& source, std::span<const Pair> pairs, bool similarity) {
  Vec2 ms, mt;
  for (const Pair& p : pairs) {
    ms = ms + source[p.source];
    mt = mt + p.target;
  }
  const double inv = 1.0 / static_cast<double>(pairs.size());
  ms = inv * ms;
  mt = inv * mt;
  double sum_cross = 0.0, sum_dot = 0.0, sum_sq = 0.0;
  for (const Pair& p : pairs) {
    const Vec2 a = source[p.source] - ms, b = p.target - mt;
    sum_cross += cross(a, b);
    sum_dot += dot(a, b);
    sum_sq += squaredNorm(a);
  }
  RigidTransform result;
  result.angle = std::atan2(sum_cross, sum_dot);  // (0, 0) gives 0: a single pair just translates
  if (similarity && sum_sq > 0.0) {
    // sum dot(R a, b) = hypot(cross, dot) at the optimal angle; > 0 unless degenerate.
    const double s = std::hypot(sum_cross, sum_dot) / sum_sq;
    if (s > 0.0) result.scale = s;
  }
  PreparedTransform fast(result);
  result.translation = fast.translation = mt - result.scale * fast.rotate(ms);
  return {result, fast};
}

// Sum of squared residuals of the transform `fast` over `pairs`.
double pairResidual(const Polygon& source, std::span<const Pair> pairs, const PreparedTransform& fast) {
  double sum = 0.0;
  for (const Pair& p : pairs) sum += squaredNorm(fast.apply(source[p.source]) - p.target);
  return sum;
}

// A transform as a point of a 4-D space measured in pixels: the image of the source
// centre, and angle and log-scale times the source radius (how far they move the
// farthest vertex). Step lengths here approximate the largest vertex displacement.
struct Coordinates {
  double v[4];
};
Coordinates toCoordinates(const Pose& pose, Vec2 centre, double radius) {
  const Vec2 c = pose.fast.apply(centre);
  return {{c.x, c.y, radius * pose.transform.angle, radius * std::log(pose.transform.scale)}};
}
RigidTransform fromCoordinates(const Coordinates& k, Vec2 centre, double radius) {
  RigidTransform t;
  t.angle = k.v[2] / radius;
  t.scale = std::exp(k.v[3] / radius);
  t.translation = Vec2{k.v[0], k.v[1]} - t.scale * t.rotate(centre);
  return t;
}
double stepNorm(const Coordinates& a, const Coordinates& b) {
  double sum = 0.0;
  for (int d = 0; d < 4; ++d) sum += (a.v[d] - b.v[d]) * (a.v[d] - b.v[d]);
  return std::sqrt(sum);
}

// What the last ICP pairing learnt per source vertex: its nearest target vertex and
// the memo of its searches, which answer most matches under the final transform at once.
struct LastPairing {
  std::vector<int> nearest;
  std::vector<NearestMemo> memos;
};

// `r_last` (optional) receives the last pairing.
RigidTransform registerWithIndex(const Polygon& source, const Polygon& target, const KnnIndex2& target_index,
                                const MatchParams& params, LastPairing* r_last = nullptr) {
  RigidTransform transform;
  if (source.empty() || target.empty()) return transform;

  // Start from the offset between the wire centroids.
  const Vec2 centre = arcLengthCentroid(source);
  transform.translation = arcLengthCentroid(target) - centre;
  double radius = 0.0;
  for (Vec2 p : source) radius = std::max(radius, distance(p, centre));
  radius = std::max(radius, 1.0);  // a single point (or a dot): any positive scale will do

  const int n = static_cast<int>(source.size());
  const double trim = std::clamp(params.trim_fraction, 0.0, 0.9);
  const int keep = std::max(1, n - static_cast<int>(std::floor(trim * n)));
  std::vector<Pair> pairs(n);
  std::vector<int> nearest_vertex(n, -1);  // per source vertex, the last one found: a search bound
  std::vector<NearestMemo> memos(n);       // per source vertex, what its last search learnt
  const std::vector<VertexEdges> target_edges = vertexEdges(target);
  auto pairUp = [&](const PreparedTransform& t) {
    const PreparedTransform fast = t;  // a local copy: not reloaded after each store
    // Plain pointers: unlike the vectors they are not reloaded after each (rare) search call.
    const Vec2* const from = source.data();
    const Vec2* const to = target.data();
    const VertexEdges* const edges = target_edges.data();
    int* const nearest = nearest_vertex.data();
    NearestMemo* const memo = memos.data();
    Pair* const out = pairs.data();
    for (int i = 0; i < n; ++i) {
      const Vec2 p = fast.apply(from[i]);
      // The last match, or on the first pass the previous vertex's (a neighbour along the contour).
      const int hint = nearest[i] >= 0 ? nearest[i] : i > 0 ? nearest[i - 1] : -1;
      const Neighbor nb = hint < 0 ? target_index.nearest(p) : target_index.nearest(p, hint, memo[i]);
      nearest[i] = nb.index;
      const ClosestPoint q = closestOnAdjacentEdges(to[nb.index], edges[nb.index], p);
      out[i] = {i, q.point, q.squared_distance};
    }
    // Total order (distance, then source index) keeps the trimmed set deterministic.
    std::nth_element(pairs.begin(), pairs.begin() + (keep - 1), pairs.end(), [](const Pair& a, const Pair& b) {
      return a.squared_distance < b.squared_distance ||
             (a.squared_distance == b.squared_distance && a.source < b.source);
    });
    double sum = 0.0;
    for (int k = 0; k < keep; ++k) sum += pairs[k].squared_distance;
    return sum;
  };

  // Point-to-point ICP converges linearly, and slowly along weakly constrained
  // directions (rotation of a roundish blob): steps shrink geometrically while
  // pointing the same way. As in Besl and McKay's accelerated ICP, such a run of
  // steps is extrapolated (geometric series, at most kMaxJump steps ahead). The jump
  // is kept only if its trimmed error does not exceed the plain step's residual, an
  // upper bound of the error plain ICP would have reached; otherwise ICP resumes
  // from the plain step.
  constexpr double kMaxJump = 8.0;
  Pose pose = prepare(transform);
  Pose fallback = pose;
  double fallback_bound = 0.0;
  bool jumped = false;
  bool have_step = false;
  Coordinates last_step{};
  for (int iter = 0; iter < params.n_iter; ++iter) {
    const double error = pairUp(pose.fast);
    if (jumped && error > fallback_bound) {
      pose = fallback;
      pairUp(pose.fast);
    }
    jumped = false;
    const std::span<const Pair> kept(pairs.data(), keep);
    // The fit maps the original source onto the paired targets directly, so it is the
    // full transform, not an increment to compose with the previous one.
    const Pose next = solveProcrustes(source, kept, params.similarity);
    const Coordinates from = toCoordinates(pose, centre, radius);
    const Coordinates to = toCoordinates(next, centre, radius);
    const double step = stepNorm(to, from);
    pose = next;
    if (step < 1e-4) break;  // vertices move by about 1e-4 px at most: converged

    Coordinates delta;
    for (int d = 0; d < 4; ++d) delta.v[d] = to.v[d] - from.v[d];
    if (have_step && iter + 1 < params.n_iter) {
      double along = 0.0, last_norm2 = 0.0;
      for (int d = 0; d < 4; ++d) {
        along += delta.v[d] * last_step.v[d];
        last_norm2 += last_step.v[d] * last_step.v[d];
      }
      const double ratio = step / std::sqrt(last_norm2);
      const double cosine = along / (step * std::sqrt(last_norm2));
      if (cosine > 0.99 && ratio < 1.0) {
        const double jump = std::min(ratio / (1.0 - ratio), kMaxJump);
        Coordinates ahead = to;
        for (int d = 0; d < 4; ++d) ahead.v[d] += jump * delta.v[d];
        fallback = next;
        fallback_bound = pairResidual(source, kept, next.fast);
        RigidTransform jumped_to = fromCoordinates(ahead, centre, radius);
        if (!params.similarity) jumped_to.scale = 1.0;
        pose = prepare(jumped_to);
        jumped = true;
        have_step = false;  // the jump is not a plain step: start a new run
        continue;
      }
    }
    last_step = delta;
    have_step = true;
  }
  // No jump is left unchecked: jumps happen only when another iteration follows.
  if (r_last) {
    r_last->nearest.swap(nearest_vertex);
    r_last->memos.swap(memos);
  }
  return pose.transform;
}

// For each vertex of `from`: the nearest vertex of `to` (after `transform`) among its
// nearest candidates whose normal agrees, or -1. Accumulates squared residuals.
// hints[i] (-1 for none) is a vertex of `to` likely near vertex i's answer; without
// one, the previous vertex's answer (a neighbour along the contour) serves. Hints
// only speed up the queries, never change their answers; so do `memos` (optional:
// per vertex of `from`, what earlier searches in `to_index` learnt; updated).
std::vector<int> matchDirection(const Polygon& from, const std::vector<Vec2>& from_normals,
                                const Polygon& to, const std::vector<Vec2>& to_normals,
                                const KnnIndex2& to_index, const RigidTransform& transform,
                                const std::vector<int>& hints, std::vector<NearestMemo>* memos,
                                const MatchParams& params, double* sum_sq, int* accepted) {
  std::vector<int> match(from.size(), -1);
  if (to.empty() || params.candidates < 1) return match;
  const PreparedTransform fast(transform);
  std::vector<Neighbor> candidates;
  int hint = -1;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Vec2 normal = fast.rotate(from_normals[i]);
    const Vec2 p = fast.apply(from[i]);
    if (hints[i] >= 0) hint = hints[i];
    // The nearest candidate usually agrees, and a nearest-point query is much cheaper
    // than the k nearest: those are gathered only when it does not.
    const Neighbor nearest = hint < 0 ? to_index.nearest(p)
                             : memos  ? to_index.nearest(p, hint, (*memos)[i])
                                      : to_index.nearest(p, hint);
    hint = nearest.index;
    const auto acceptIfAgreeing = [&](const Neighbor& c) {
      if (dot(normal, to_normals[c.index]) < params.min_normal_dot) return false;
      match[i] = c.index;
      *sum_sq += c.squared_distance;
      ++*accepted;
      return true;
    };
    if (acceptIfAgreeing(nearest)) continue;
    to_index.kNearest(p, params.candidates, candidates, hint);
    // Candidates come sorted by (distance, index): the first agreeing one wins.
    for (const Neighbor& c : candidates)
      if (acceptIfAgreeing(c)) break;
  }
  return match;
}

}  // namespace

std::vector<Vec2> vertexNormals(const Polygon& polygon) {
  const int n = static_cast<int>(polygon.size());
  std::vector<Vec2> normals(n);
  if (n == 0) return normals;
  // With positive signedArea (clockwise on screen, y down) the outside lies to the
  // left of each edge direction d, i.e. along (d.y, -d.x). Flip for the other orientation.
  const double side = signedArea(polygon) < 0.0 ? -1.0 : 1.0;
  struct Edge {  // from vertex i to i + 1
    Vec2 dir, normal;    // unit direction, outward unit normal
    bool valid = false;  // non-zero length
  };
  std::vector<Edge> edges(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 d = polygon[i + 1 < n ? i + 1 : 0] - polygon[i];
    const double len = norm(d);
    if (len <= 0.0) continue;
    edges[i] = {(1.0 / len) * d, (side / len) * Vec2{d.y, -d.x}, true};
  }
  // Nearest non-degenerate edge before / from each vertex (duplicate vertices are skipped).
  auto valid_edge = [&](int start, int step) {
    for (int k = 0, e = start; k < n; ++k, e = step > 0 ? (e + 1 < n ? e + 1 : 0) : (e > 0 ? e - 1 : n - 1))
      if (edges[e].valid) return e;
    return -1;
  };
  for (int i = 0; i < n; ++i) {
    const int prev = valid_edge(i > 0 ? i - 1 : n - 1, -1);
    const int next = valid_edge(i, +1);
    if (prev < 0 || next < 0) continue;  // every edge has zero length: no direction
    const Vec2 sum = edges[prev].normal + edges[next].normal;
    const double len = norm(sum);
    // Opposite edge normals: a zero-width hair whose tip is at this vertex; the
    // incoming direction points out through the tip.
    normals[i] = len > 1e-9 ? (1.0 / len) * sum : edges[prev].dir;
  }
  return normals;
}

RigidTransform registerContours(const Polygon& source, const Polygon& target, const MatchParams& params) {
  if (source.empty() || target.empty()) return {};
  const KnnIndex2 index(target, /*many_hinted_queries=*/true);
  return registerWithIndex(source, target, index, params);
}

PreparedContour::PreparedContour(const Polygon& contour)
    : vertices(&contour),
      normals(vertexNormals(contour)),
      // ICP queries it n_iter times per vertex, with hints.
      index(contour.empty() ? nullptr : std::make_shared<const KnnIndex2>(contour, /*many_hinted_queries=*/true)) {}

FrameMatch matchContours(const Polygon& from, const Polygon& to, const MatchParams& params) {
  return matchContours(PreparedContour(from), PreparedContour(to), params);
}

FrameMatch matchContours(const PreparedContour& prepared_from, const PreparedContour& prepared_to,
                         const MatchParams& params) {
  const Polygon& from = *prepared_from.vertices;
  const Polygon& to = *prepared_to.vertices;
  FrameMatch result;
  result.forward.assign(from.size(), -1);
  result.backward.assign(to.size(), -1);
  if (from.empty() || to.empty()) return result;

  const KnnIndex2& to_index = *prepared_to.index;
  const KnnIndex2& from_index = *prepared_from.index;
  LastPairing last;
  result.transform = registerWithIndex(from, to, to_index, params, &last);
  const std::vector<int>& forward_hints = last.nearest;
  const std::vector<Vec2>& from_normals = prepared_from.normals;
  const std::vector<Vec2>& to_normals = prepared_to.normals;
  // Backward hints: a vertex of `from` whose last ICP pairing was with this vertex of `to`.
  std::vector<int> backward_hints(to.size(), -1);
  for (std::size_t i = 0; i < from.size(); ++i)
    if (forward_hints[i] >= 0) backward_hints[forward_hints[i]] = static_cast<int>(i);

  // Plain nearest neighbours are not enough: where a slot closes (two walls of the
  // shape come within a pixel or two), a vertex's nearest neighbour often sits on the
  // opposite wall, whose normal points the other way. Matching across the slot would
  // make the animated vertex jump walls, so only candidates whose normal agrees count.
  double sum_sq = 0.0;
  int accepted = 0;
  result.forward = matchDirection(from, from_normals, to, to_normals, to_index, result.transform, forward_hints,
                                  &last.memos, params, &sum_sq, &accepted);
  double unused_sum = 0.0;
  int unused_count = 0;
  result.backward = matchDirection(to, to_normals, from, from_normals, from_index, result.transform.inverse(),
                                   backward_hints, nullptr, params, &unused_sum, &unused_count);
  // Length guard: the median aligned match length of the pair, both directions.
  const PreparedTransform forward_motion(result.transform);
  auto length = [&](int i, int j) { return distance(forward_motion.apply(from[i]), to[j]); };
  std::vector<double> lengths;
  for (std::size_t i = 0; i < from.size(); ++i)
    if (result.forward[i] >= 0) lengths.push_back(length(static_cast<int>(i), result.forward[i]));
  for (std::size_t j = 0; j < to.size(); ++j)
    if (result.backward[j] >= 0) lengths.push_back(length(result.backward[j], static_cast<int>(j)));
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    const double limit = std::max(params.length_factor * lengths[lengths.size() / 2], params.length_floor);
    for (std::size_t i = 0; i < from.size(); ++i)
      if (result.forward[i] >= 0 && length(static_cast<int>(i), result.forward[i]) > limit) {
        sum_sq -= std::pow(length(static_cast<int>(i), result.forward[i]), 2);
        --accepted;
        result.forward[i] = -1;
      }
    for (std::size_t j = 0; j < to.size(); ++j)
      if (result.backward[j] >= 0 && length(result.backward[j], static_cast<int>(j)) > limit) result.backward[j] = -1;
  }
  result.rms_residual = accepted > 0 ? std::sqrt(std::max(0.0, sum_sq) / accepted) : 0.0;
  return result;
}

}  // namespace tutrace
