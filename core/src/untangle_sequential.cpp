// Sequential untangling: linear in the number of frames, crossing-free by construction.
//
// The animated cycle is carried from frame f to f+1. Each of its M animated vertices
// sits on a key vertex of cycle f; moved by the frame's ICP motion it predicts a
// position on frame f+1. A dynamic program then picks a circular, monotone assignment
// of the animated vertices to key vertices of cycle f+1 (a DTW over the two cycles
// once a cut point is fixed), where
//   - several consecutive animated vertices may share a key vertex (detail vanishing),
//   - one animated vertex may split into several (detail appearing: the new ones share
//     its history), at a cost `split_penalty`,
//   - key vertices may be skipped only where they lie within `skip_tolerance` of the
//     chord that replaces them, so the animated cycle keeps the contour's shape,
//   - the cost of a placement is the squared distance between prediction and key
//     vertex, its tangential part down-weighted (sliding costs no shape), plus a penalty when their normals disagree (a match across a thin gap
//     lands on the opposite wall, whose normal points the other way).
// Monotone, one-turn assignments keep every frame's vertices in the key cycle's
// circular order, so animated vertices never swap (no twist). The cut point is the
// animated vertex whose prediction lands closest to a key vertex.
// At the end, animated vertices that stay within `retire_tolerance` of their
// neighbours' chord on every frame carry no shape and are retired, which bounds N.
#include <algorithm>
#include <limits>
#include <queue>

#include "tutrace/error.h"
#include "tutrace/untangle.h"

namespace tutrace {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct FrameNodes {
  std::vector<int> key;     // key vertex index on this frame, in circular order
  std::vector<int> parent;  // node index on the previous frame (-1 on the first frame)
};

class Carrier {
 public:
  Carrier(const TutraceComplex& complex, const UntangleParams& params) : complex_(complex), params_(params) {}

  // Nodes of frame f+1 from those of frame f; r_splits counts added animated vertices.
  FrameNodes step(int f, const FrameNodes& current, int* r_splits) const {
    const Polygon& from = complex_.key_cycles[f];
    const Polygon& to = complex_.key_cycles[f + 1];
    const int m = static_cast<int>(current.key.size());
    const int n = static_cast<int>(to.size());
    const int window = std::max(1, params_.max_skip);
    const RigidTransform& motion = complex_.motion[f];
    const std::vector<Vec2> from_normals = vertexNormals(from);
    const std::vector<Vec2> to_normals = vertexNormals(to);
    std::vector<Vec2> predicted(m), predicted_normal(m);
    for (int i = 0; i < m; ++i) {
      predicted[i] = motion.apply(from[current.key[i]]);
      predicted_normal[i] = motion.rotate(from_normals[current.key[i]]);
    }
    const double normal_penalty = params_.normal_penalty;
    // An animated vertex sharing its key vertex with the previous one carries no shape
    // on this frame: it may move cheaply to where detail appears instead of a split.
    std::vector<double> weight(m, 1.0);
    for (int i = 0; i < m; ++i)
      if (current.key[i] == current.key[(i + m - 1) % m]) weight[i] = params_.spare_weight;
    // Sliding along the contour costs no shape, moving off it does: the offset is
    // split along the key vertex's normal and tangent and the tangent part down-weighted.
    const double tangential = params_.tangential_weight;
    auto place = [&](int i, int j) {
      const Vec2 d = predicted[i] - to[j];
      const double along_normal = dot(d, to_normals[j]);
      const double d2 = along_normal * along_normal + tangential * (squaredNorm(d) - along_normal * along_normal);
      return weight[i] * (dot(predicted_normal[i], to_normals[j]) < 0.5 ? d2 + normal_penalty : d2);
    };

    // Cut point: the best-placed animated vertex and its key vertex; and each animated
    // vertex's best key vertex, which centres the band the dynamic program searches.
    int anchor = 0, anchor_key = 0;
    double best = kInfinity;
    std::vector<int> nearest(m, 0);
    for (int i = 0; i < m; ++i) {
      double best_i = kInfinity;
      for (int j = 0; j < n; ++j) {
        const double c = place(i, j);
        if (c < best_i) { best_i = c; nearest[i] = j; }
      }
      if (best_i < best) { best = best_i; anchor = i; anchor_key = nearest[i]; }
    }

    // Unwrapped key positions 0..n relative to the anchor's key vertex.
    auto keyAt = [&](int jj) { return (anchor_key + jj) % n; };
    auto avAt = [&](int r) { return (anchor + r) % m; };
    // skippable[jj * window + w - 1]: the key vertices strictly between jj and jj + w
    // lie within skip_tolerance of the chord.
    std::vector<char> skippable(static_cast<std::size_t>(n + 1) * window, 0);
    for (int jj = 0; jj <= n; ++jj) {
      for (int w = 1; w <= window && jj + w <= n + window; ++w) {
        bool ok = true;
        const Vec2 a = to[keyAt(jj)], b = to[keyAt(jj + w)];
        for (int k = 1; k < w && ok; ++k) ok = pointSegmentDistance(to[keyAt(jj + k)], a, b) <= params_.skip_tolerance;
        skippable[static_cast<std::size_t>(jj) * window + (w - 1)] = ok;
      }
    }
    auto canJump = [&](int from_jj, int to_jj) {
      const int w = to_jj - from_jj;
      return w == 0 || (w <= window && skippable[static_cast<std::size_t>(from_jj) * window + (w - 1)]);
    };

    // Band: row r searches key positions around its best key vertex (unwrapped relative
    // to the anchor and made monotone from both ends), so a frame costs O(M * band *
    // window) instead of O(M * n * window). A band that admits no solution (a detail
    // closing far from every prediction) falls back to the whole grid.
    const int band = std::max(16, 2 * window);
    std::vector<int> centre_front(m), centre_back(m), lo(m), hi(m);
    for (int r = 0; r < m; ++r) {
      int jj = ((nearest[avAt(r)] - anchor_key) % n + n) % n;
      if (jj + n / 2 < static_cast<int>(static_cast<long long>(r) * n / m)) jj += n;
      centre_front[r] = centre_back[r] = std::min(jj, n);
    }
    for (int r = 1; r < m; ++r) centre_front[r] = std::max(centre_front[r], centre_front[r - 1]);
    for (int r = m - 2; r >= 0; --r) centre_back[r] = std::min(centre_back[r], centre_back[r + 1]);
    for (int r = 0; r < m; ++r) {
      lo[r] = std::max(0, std::min(centre_front[r], centre_back[r]) - band);
      hi[r] = std::min(n, std::max(centre_front[r], centre_back[r]) + band);
    }
    lo[0] = 0;

    // cost[r * (n + 1) + jj]: animated vertex r's last child sits on key jj.
    const std::size_t width = static_cast<std::size_t>(n) + 1;
    std::vector<double> cost(static_cast<std::size_t>(m) * width);
    std::vector<int> back(cost.size(), -1);       // predecessor key position
    std::vector<char> by_split(cost.size(), 0);   // predecessor in the same row (a split)
    const double merge_penalty = 1.0;
    auto solve = [&](const std::vector<int>& row_lo, const std::vector<int>& row_hi) {
      std::fill(cost.begin(), cost.end(), kInfinity);
      for (int r = 0; r < m; ++r) {
        const int i = avAt(r);
        double* row = cost.data() + r * width;
        const double* previous = r > 0 ? cost.data() + (r - 1) * width : nullptr;
        for (int jj = row_lo[r]; jj <= row_hi[r]; ++jj) {
          const std::size_t at = r * width + jj;
          const double here = place(i, keyAt(jj));
          if (r == 0) {
            if (jj == 0) row[0] = here;
          } else {
            for (int jp = std::max(row_lo[r - 1], jj - window); jp <= std::min(jj, row_hi[r - 1]); ++jp) {
              if (previous[jp] == kInfinity || !canJump(jp, jj)) continue;
              const double c = previous[jp] + here + (jp == jj ? merge_penalty : 0.0);
              if (c < cost[at]) { cost[at] = c; back[at] = jp; by_split[at] = 0; }
            }
          }
          // A split: a further child of the same animated vertex.
          for (int jp = std::max(row_lo[r], jj - window); jp < jj; ++jp) {
            if (row[jp] == kInfinity || !canJump(jp, jj)) continue;
            const double c = row[jp] + params_.split_penalty;
            if (c < cost[at]) { cost[at] = c; back[at] = jp; by_split[at] = 1; }
          }
        }
      }
      // Close the cycle: from the last animated vertex's key back round to the anchor's.
      int end = -1;
      double end_cost = kInfinity;
      for (int jj = std::max(0, n - window); jj <= n; ++jj) {
        const double c = cost[(m - 1) * width + jj];
        if (c == kInfinity || !canJump(jj, n)) continue;
        const double total = c + (jj == n ? merge_penalty : 0.0);
        if (total < end_cost) { end_cost = total; end = jj; }
      }
      return end;
    };
    int end = solve(lo, hi);
    if (end < 0) {
      std::fill(lo.begin(), lo.end(), 0);
      std::fill(hi.begin(), hi.end(), n);
      end = solve(lo, hi);
    }
    if (end < 0) throw Error(ErrorKind::BadInput, "untangling: no order-preserving correspondence between frames " +
                                                      std::to_string(f) + " and " + std::to_string(f + 1));
    // Walk back to the fixed start (anchor, key 0), collecting each animated vertex's children.
    std::vector<std::vector<int>> children(m);
    for (int r = m - 1, jj = end;;) {
      children[r].push_back(jj);
      if (r == 0 && jj == 0) break;
      const std::size_t at = r * width + jj;
      if (!by_split[at]) --r;
      jj = back[at];
    }
    FrameNodes next;
    for (int r = 0; r < m; ++r) {
      std::sort(children[r].begin(), children[r].end());
      for (int jj : children[r]) {
        next.key.push_back(keyAt(jj));
        next.parent.push_back(avAt(r));
      }
      *r_splits += static_cast<int>(children[r].size()) - 1;
    }
    return next;
  }

 private:
  const TutraceComplex& complex_;
  const UntangleParams& params_;
};

// Retires animated vertices that stay on their neighbours' chord on every frame.
int retireRedundant(AnimatedCycle& cycle, const TutraceComplex& complex, double tolerance) {
  const int frames = cycle.frame_count;
  const int count = cycle.vertexCount();
  if (count <= 3 || tolerance < 0.0) return 0;
  std::vector<int> prev(count), next(count), version(count, 0);
  for (int v = 0; v < count; ++v) { prev[v] = (v + count - 1) % count; next[v] = (v + 1) % count; }
  std::vector<char> alive(count, 1);
  auto deviation = [&](int v) {
    double worst = 0.0;
    for (int f = 0; f < frames && worst <= tolerance; ++f) {
      const Polygon& kc = complex.key_cycles[f];
      worst = std::max(worst, pointSegmentDistance(kc[cycle.at(v, f)], kc[cycle.at(prev[v], f)], kc[cycle.at(next[v], f)]));
    }
    return worst;
  };
  using Entry = std::tuple<double, int, int>;  // deviation, vertex, version
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (int v = 0; v < count; ++v)
    if (const double d = deviation(v); d <= tolerance) heap.emplace(d, v, 0);
  int alive_count = count, retired = 0;
  while (!heap.empty() && alive_count > 3) {
    auto [d, v, ver] = heap.top();
    heap.pop();
    if (!alive[v] || ver != version[v]) continue;
    alive[v] = 0;
    --alive_count;
    ++retired;
    next[prev[v]] = next[v];
    prev[next[v]] = prev[v];
    for (int u : {prev[v], next[v]}) {
      ++version[u];
      if (const double du = deviation(u); du <= tolerance) heap.emplace(du, u, version[u]);
    }
  }
  std::vector<int> kept;
  for (int v = 0; v < count; ++v)
    if (alive[v]) kept.insert(kept.end(), cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v) * frames,
                              cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v + 1) * frames);
  cycle.key_index.swap(kept);
  return retired;
}

}  // namespace

UntangleResult untangleSequential(const TutraceComplex& complex, const UntangleParams& params,
                                  const Progress& progress) {
  const int frames = complex.frameCount();
  if (frames == 0) throw Error(ErrorKind::BadInput, "untangling: the shot has no frame");
  if (static_cast<int>(complex.motion.size()) != frames - 1)
    throw std::logic_error("untangleSequential: the complex has no ICP motion per frame pair");
  UntangleResult result;
  std::vector<FrameNodes> nodes(frames);
  const int n0 = complex.cycleSize(0);
  for (int i = 0; i < n0; ++i) { nodes[0].key.push_back(i); nodes[0].parent.push_back(-1); }
  const Carrier carrier(complex, params);
  for (int f = 0; f + 1 < frames; ++f) {
    if (progress.cancelled()) throw Cancelled{};
    nodes[f + 1] = carrier.step(f, nodes[f], &result.splits);
    progress.report(0.9 * (f + 1) / frames);
  }
  // Each node of the last frame is one animated vertex; follow parents back.
  const int count = static_cast<int>(nodes[frames - 1].key.size());
  result.cycle.frame_count = frames;
  result.cycle.key_index.assign(static_cast<std::size_t>(count) * frames, 0);
  for (int v = 0; v < count; ++v) {
    int node = v;
    for (int f = frames - 1; f >= 0; --f) {
      result.cycle.key_index[static_cast<std::size_t>(v) * frames + f] = nodes[f].key[node];
      node = nodes[f].parent[node];
    }
  }
  result.path_count = count;
  result.retired = retireRedundant(result.cycle, complex, params.retire_tolerance);
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
