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
// neighbours' chord on every frame carry no shape and are retired, which bounds N
// (untangle_retire.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tutrace/error.h"
#include "tutrace/untangle.h"
#include "untangle/untangle_retire.h"

namespace tutrace {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMergePenalty = 1.0;  // several animated vertices on one key vertex

struct FrameNodes {
  std::vector<int> key;     // key vertex index on this frame, in circular order
  std::vector<int> parent;  // node index on the previous frame (-1 on the first frame)
};

// Cost of placing an animated vertex (prediction p with normal p_normal, weight w) on a
// key vertex k with normal k_normal. Sliding along the contour costs no shape, moving
// off it does: the offset is split along the key vertex's normal and tangent and the
// tangent part down-weighted.
inline double placementCost(Vec2 p, Vec2 p_normal, double w, Vec2 k, Vec2 k_normal, double tangential,
                            double normal_penalty) {
  const Vec2 d = p - k;
  const double along_normal = dot(d, k_normal);
  const double d2 = along_normal * along_normal + tangential * (squaredNorm(d) - along_normal * along_normal);
  return w * (dot(p_normal, k_normal) < 0.5 ? d2 + normal_penalty : d2);
}

class Carrier {
 public:
  Carrier(const TutraceComplex& complex, const UntangleParams& params) : complex_(complex), params_(params) {
    // Each key cycle is the target of one step and the source of the next: normals once per frame.
    normals_.reserve(complex.key_cycles.size());
    for (const Polygon& cycle : complex.key_cycles) normals_.push_back(vertexNormals(cycle));
  }

  // Nodes of frame f+1 from those of frame f; r_splits counts added animated vertices.
  // Not const: it reuses the work buffers below, so a step allocates almost nothing.
  FrameNodes step(int f, const FrameNodes& current, int* r_splits) {
    const Polygon& to = complex_.key_cycles[f + 1];
    const std::vector<Vec2>& to_normals = normals_[f + 1];
    const int m = static_cast<int>(current.key.size());
    const int n = static_cast<int>(to.size());
    const int window = std::max(1, params_.max_skip);
    predict(f, current);
    const double tangential = params_.tangential_weight;
    const double normal_penalty = params_.normal_penalty;
    auto place = [&](int i, int j) {
      return placementCost(predicted_[i], predicted_normal_[i], weight_[i], to[j], to_normals[j], tangential,
                           normal_penalty);
    };

    // Cut point: the best-placed animated vertex and its key vertex; and each animated
    // vertex's best key vertex, which centres the band the dynamic program searches.
    nearest_.assign(m, 0);
    Unrolled frame{m, n, 0, 0};
    double best = kInfinity;
    findNearest(to, place);
    for (int i = 0; i < m; ++i)
      if (nearest_cost_[i] < best) { best = nearest_cost_[i]; frame.anchor = i; frame.anchor_key = nearest_[i]; }

    unroll(frame, to, to_normals);
    buildJumps(n, window);
    setBands(frame, window);
    int end = search(frame);
    if (end < 0) {
      std::fill(lo_.begin(), lo_.end(), 0);
      std::fill(hi_.begin(), hi_.end(), n);
      end = search(frame);
    }
    if (end < 0) throw Error(ErrorKind::BadInput, "untangling: no order-preserving correspondence between frames " +
                                                      std::to_string(f) + " and " + std::to_string(f + 1));
    FrameNodes next = walkBack(frame, end);
    *r_splits += static_cast<int>(next.key.size()) - m;
    return next;
  }

 private:
  struct Cell {
    int r, jj;
  };

  // One frame pair, cut at the anchor: rows r = 0..m-1 are the animated vertices from
  // the anchor on, and unwrapped key positions jj = 0..n the key vertices of the next
  // frame from the anchor's key vertex on.
  struct Unrolled {
    int m, n;
    int anchor, anchor_key;
    int animated(int r) const { return (anchor + r) % m; }  // the animated vertex of row r
  };

  // predicted_, predicted_normal_: where frame f's ICP motion takes each animated
  // vertex's key vertex and normal; weight_: its placement weight, spare_weight for a
  // vertex that shares its key vertex with the previous one.
  void predict(int f, const FrameNodes& current) {
    const Polygon& from = complex_.key_cycles[f];
    const std::vector<Vec2>& from_normals = normals_[f];
    const int m = static_cast<int>(current.key.size());
    const PreparedTransform motion(complex_.motion[f]);
    predicted_.resize(m);
    predicted_normal_.resize(m);
    weight_.assign(m, 1.0);
    for (int i = 0; i < m; ++i) {
      predicted_[i] = motion.apply(from[current.key[i]]);
      predicted_normal_[i] = motion.rotate(from_normals[current.key[i]]);
      // An animated vertex sharing its key vertex with the previous one carries no shape
      // on this frame: it may move cheaply to where detail appears instead of a split.
      if (current.key[i] == current.key[(i + m - 1) % m]) weight_[i] = params_.spare_weight;
    }
  }

  // The key vertices by unwrapped position (key_at_, key_pos_ and their coordinates and
  // normals apart, key_x_ .. key_ny_) and the predictions by row (row_pos_, row_normal_,
  // row_weight_), in the dynamic program's order.
  void unroll(const Unrolled& frame, const Polygon& to, const std::vector<Vec2>& to_normals) {
    const int m = frame.m, n = frame.n;
    key_at_.resize(n + 1);
    key_pos_.resize(n + 1);
    key_x_.resize(n + 1);
    key_y_.resize(n + 1);
    key_nx_.resize(n + 1);
    key_ny_.resize(n + 1);
    here_.resize(n + 1);
    for (int jj = 0; jj <= n; ++jj) {
      key_at_[jj] = (frame.anchor_key + jj) % n;
      key_pos_[jj] = to[key_at_[jj]];
      key_x_[jj] = key_pos_[jj].x;
      key_y_[jj] = key_pos_[jj].y;
      key_nx_[jj] = to_normals[key_at_[jj]].x;
      key_ny_[jj] = to_normals[key_at_[jj]].y;
    }
    row_pos_.resize(m);
    row_normal_.resize(m);
    row_weight_.resize(m);
    for (int r = 0; r < m; ++r) {
      row_pos_[r] = predicted_[frame.animated(r)];
      row_normal_[r] = predicted_normal_[frame.animated(r)];
      row_weight_[r] = weight_[frame.animated(r)];
    }
  }

  // Band: row r searches key positions [lo_[r], hi_[r]] around its best key vertex
  // (unwrapped relative to the anchor and made monotone from both ends), so a frame
  // costs O(M * band * window) instead of O(M * n * window). A band that admits no
  // solution (a detail closing far from every prediction) falls back to the whole grid.
  void setBands(const Unrolled& frame, int window) {
    const int m = frame.m, n = frame.n;
    const int band = std::max(16, 2 * window);
    centre_front_.resize(m);
    centre_back_.resize(m);
    lo_.resize(m);
    hi_.resize(m);
    for (int r = 0; r < m; ++r) {
      int jj = ((nearest_[frame.animated(r)] - frame.anchor_key) % n + n) % n;
      if (jj + n / 2 < static_cast<int>(static_cast<long long>(r) * n / m)) jj += n;
      centre_front_[r] = centre_back_[r] = std::min(jj, n);
    }
    for (int r = 1; r < m; ++r) centre_front_[r] = std::max(centre_front_[r], centre_front_[r - 1]);
    for (int r = m - 2; r >= 0; --r) centre_back_[r] = std::min(centre_back_[r], centre_back_[r + 1]);
    for (int r = 0; r < m; ++r) {
      lo_[r] = std::max(0, std::min(centre_front_[r], centre_back_[r]) - band);
      hi_[r] = std::min(n, std::max(centre_front_[r], centre_back_[r]) + band);
    }
    lo_[0] = 0;
  }

  // The end of the cheapest assignment within the bands (its key position in the last
  // row), or -1. Bounds are tried in turn before the unbounded search: multiples of a
  // lower bound of the optimum (each row placed on its cheapest key vertex), plus one
  // merge per row as a floor. On the real sequences the optimum is 1-50 times that lower
  // bound (median about 3), so the factors grow fast: a failed search costs as much as
  // the extra cells a looser bound keeps. Most frames end within the first two.
  // Only sound when every placement and penalty is >= 0 (see placementCost).
  int search(const Unrolled& frame) {
    const int m = frame.m;
    const bool bounded = params_.spare_weight >= 0.0 && params_.tangential_weight >= 0.0 &&
                         params_.tangential_weight <= 1.0 && params_.normal_penalty >= 0.0 &&
                         params_.split_penalty >= 0.0 && m > 0 && m < 100000;
    if (bounded) {
      suffix_.assign(m, 0.0);
      for (int r = m - 2; r >= 0; --r) suffix_[r] = suffix_[r + 1] + nearest_cost_[frame.animated(r + 1)];
      const double lower = suffix_[0] + nearest_cost_[frame.anchor];
      for (const double factor : {2.5, 6.0, 15.0, 48.0})
        if (const int end = solve(m, frame.n, factor * lower + m); end >= 0) return end;
    }
    suffix_.assign(m, 0.0);
    return solve(m, frame.n, kInfinity);
  }

  // The dynamic program over rows r = 0..m-1 and key positions jj = 0..n, within the
  // bands: cost_[r * (n + 1) + jj] is the cheapest assignment whose row r's last child
  // sits on key jj, back_ its predecessor. Returns the end, or -1 when there is none
  // within `bound`. Each row reads only cells written by the current search, so nothing
  // is cleared. Candidates are tried in increasing predecessor position and replace the
  // best only when strictly cheaper (merges before splits): the tie-breaking of the
  // plain O(window) scan, which this reproduces while visiting only the allowed jumps.
  //
  // It also drops every cell that cannot lie on a path no dearer than `bound`: its cost
  // plus the cheapest placements of the rows after it (suffix_) exceeds the bound.
  // Placements and penalties are >= 0, so the full search's path, when no dearer than
  // the bound, loses none of its cells; every other cell only loses candidates, so its
  // cost can only grow and never undercuts (nor ties ahead of) the full search's choice.
  // Hence an end no dearer than the bound is exactly the full search's end, with the same
  // cells and predecessors. A row is computed from the previous row's first kept cell to
  // as far as a kept cell can jump.
  int solve(int m, int n, double bound) {
    const std::size_t width = static_cast<std::size_t>(n) + 1;
    if (cost_.size() < static_cast<std::size_t>(m) * width) {
      cost_.resize(static_cast<std::size_t>(m) * width);
      back_.resize(cost_.size());
    }
    // Relative slack absorbing the rounding of the sums compared (far below any cost gap).
    const double limit = bound + 1e-9 * bound;
    // Plain local copies: the stores below cannot alias them, so they stay in registers.
    const int rows = m;
    const double merge = kMergePenalty, split_cost = params_.split_penalty, tangent = params_.tangential_weight,
                 penalty = params_.normal_penalty;
    const int* const jump_begin = jump_begin_.data();
    const int* const jump_from = jump_from_.data();
    const int* const jump_reach = jump_reach_.data();
    const int* const row_lo = lo_.data();
    const int* const row_hi = hi_.data();
    const double* const suffix = suffix_.data();
    const double* const key_x = key_x_.data();
    const double* const key_y = key_y_.data();
    const double* const key_nx = key_nx_.data();
    const double* const key_ny = key_ny_.data();
    double* const here = here_.data();
    double* const cost = cost_.data();
    int* const back = back_.data();
    int prev_first = 0, prev_last = -1;  // kept cells of the previous row lie in [prev_first, prev_last]
    int prev_reach = 0;                  // farthest key position they can jump to
    for (int r = 0; r < rows; ++r) {
      double* const row = cost + r * width;
      const double* const previous = r > 0 ? cost + (r - 1) * width : nullptr;
      int* const row_back = back + r * width;
      const double row_suffix = suffix[r];
      const int start = r > 0 ? std::max(row_lo[r], prev_first) : 0;
      const int stop = row_hi[r];
      int first = -1, last = -1;
      int reach = prev_reach, next_reach = 0;
      int row_end = std::min(stop, reach);
      // The row's placements first, in a loop the compiler vectorizes: placementCost's
      // operations on the key vertices' coordinates, so the same bits. Past prev_reach
      // a cell has no candidate from the previous row, only splits: no placement.
      {
        const Vec2 p = row_pos_[r], pn = row_normal_[r];
        const double w = row_weight_[r];
        for (int jj = start; jj <= row_end; ++jj) {
          const double dx = p.x - key_x[jj], dy = p.y - key_y[jj];
          const double along_normal = dx * key_nx[jj] + dy * key_ny[jj];
          const double d2 = along_normal * along_normal + tangent * ((dx * dx + dy * dy) - along_normal * along_normal);
          // d2 + 0.0 is d2: a sum with a square in it is never -0.0.
          const double extra = pn.x * key_nx[jj] + pn.y * key_ny[jj] < 0.5 ? penalty : 0.0;
          here[jj] = w * (d2 + extra);
        }
      }
      for (int jj = start; jj <= row_end; ++jj) {
        double cell = kInfinity;
        int from = -1;  // predecessor key position * 2, + 1 for a split
        const int* const jumps_begin = jump_from + jump_begin[jj];
        const int* const jumps_end = jump_from + jump_begin[jj + 1];
        // An unreachable predecessor costs infinity, and infinity is never strictly
        // cheaper: no need to test for it. Row 0 has no previous row (prev_last = -1)
        // and starts at the anchor's key vertex.
        if (r == 0 && jj == 0) cell = here[0];
        if (jumps_end - jumps_begin == 1) {
          // Only the jump of one key edge (from jj - 1, always allowed): most key
          // positions of a decimated contour. The same candidates in the same order.
          const int s = jj - 1;
          if (s >= prev_first && s <= prev_last) {
            const double c = previous[s] + here[jj] + 0.0;
            if (c < cell) { cell = c; from = 2 * s; }
          }
          if (jj <= prev_last) {
            const double c = previous[jj] + here[jj] + merge;
            if (c < cell) { cell = c; from = 2 * jj; }
          }
          if (s >= start) {  // a split: a further child of the same animated vertex
            const double c = row[s] + split_cost;
            if (c < cell) { cell = c; from = 2 * s + 1; }
          }
        } else {
          for (const int* jp = jumps_begin; jp != jumps_end && *jp <= prev_last; ++jp) {
            if (*jp < prev_first) continue;
            const double c = previous[*jp] + here[jj] + 0.0;
            if (c < cell) { cell = c; from = 2 * *jp; }
          }
          if (jj <= prev_last) {
            const double c = previous[jj] + here[jj] + merge;
            if (c < cell) { cell = c; from = 2 * jj; }
          }
          for (const int* jp = jumps_begin; jp != jumps_end; ++jp) {  // splits
            if (*jp < start) continue;
            const double c = row[*jp] + split_cost;
            if (c < cell) { cell = c; from = 2 * *jp + 1; }
          }
        }
        if (cell + row_suffix > limit) { cell = kInfinity; from = -1; }
        if (cell != kInfinity) {
          if (first < 0) first = jj;
          last = jj;
          const int jump_to = jump_reach[jj];  // >= jj
          next_reach = std::max(next_reach, jump_to);
          if (jump_to > reach) {  // a split reaches further (cells with no placement)
            reach = jump_to;
            row_end = std::min(stop, reach);
          }
        }
        row[jj] = cell;
        row_back[jj] = from;
      }
      if (first < 0) return -1;
      prev_first = first;
      prev_last = last;
      prev_reach = next_reach;
    }
    // Close the cycle: from the last animated vertex's key back round to the anchor's.
    int end = -1;
    double end_cost = kInfinity;
    const double* last_row = cost_.data() + (m - 1) * width;
    auto close = [&](int jj, double extra) {
      if (jj < prev_first || jj > prev_last || last_row[jj] == kInfinity) return;
      const double total = last_row[jj] + extra;
      if (total < end_cost) { end_cost = total; end = jj; }
    };
    for (int k = jump_begin_[n]; k < jump_begin_[n + 1]; ++k) close(jump_from_[k], 0.0);
    close(n, kMergePenalty);
    return end_cost <= bound ? end : -1;
  }

  // The nodes of the next frame from the assignment ending at `end`: the walk back to the
  // fixed start (anchor, key 0) meets every row, from the last, and each row's children
  // in decreasing key position; reversed, it lists them in cycle order.
  FrameNodes walkBack(const Unrolled& frame, int end) {
    const std::size_t width = static_cast<std::size_t>(frame.n) + 1;
    path_.clear();
    for (int r = frame.m - 1, jj = end;;) {
      path_.push_back({r, jj});
      if (r == 0 && jj == 0) break;
      const int from = back_[r * width + jj];
      if (from % 2 == 0) --r;  // not a split: the previous animated vertex
      jj = from / 2;
    }
    FrameNodes next;
    next.key.reserve(path_.size());
    next.parent.reserve(path_.size());
    for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
      next.key.push_back(key_at_[it->jj]);
      next.parent.push_back(frame.animated(it->r));
    }
    return next;
  }
  // nearest_[i], nearest_cost_[i]: the key vertex of `to` where animated vertex i is
  // cheapest to place (the lowest index among equals), as a scan of every key vertex
  // finds it. A placement costs at least weight * min(1, tangential_weight) * |d|^2
  // (d: the offset, the normal penalty being >= 0), so key vertices are visited
  // outwards in x order from the prediction, the scan stops on each side once the bound
  // of the horizontal offset alone exceeds the best cost found, and a key vertex whose
  // own bound does is skipped: a few placements instead of all.
  template <class Place>
  void findNearest(const Polygon& to, const Place& place) {
    const int m = static_cast<int>(predicted_.size());
    const int n = static_cast<int>(to.size());
    nearest_cost_.assign(m, kInfinity);
    const double tangential = params_.tangential_weight;
    // The bound's factor, a little below the exact one to absorb rounding; no pruning
    // for parameters where the bound does not hold (or is too weak to be useful).
    const double factor = std::min(1.0, tangential) - 1e-9;
    const bool prune = factor > 0.0 && tangential <= 1e3 && params_.normal_penalty >= 0.0 && params_.spare_weight >= 0.0;
    if (!prune) {
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j)
          if (const double c = place(i, j); c < nearest_cost_[i]) { nearest_cost_[i] = c; nearest_[i] = j; }
      return;
    }
    // Sorted as (x, index) pairs held together: no indirection in the comparisons, and
    // the order is total, so the same as sorting indices by the same key.
    sort_buffer_.resize(n);
    for (int j = 0; j < n; ++j) sort_buffer_[j] = {to[j].x, j};
    std::sort(sort_buffer_.begin(), sort_buffer_.end(),
              [](const XKey& a, const XKey& b) { return a.x < b.x || (a.x == b.x && a.index < b.index); });
    by_x_.resize(n);
    xs_.resize(n);
    ys_.resize(n);
    for (int k = 0; k < n; ++k) {
      by_x_[k] = sort_buffer_[k].index;
      xs_[k] = sort_buffer_[k].x;
      ys_[k] = to[sort_buffer_[k].index].y;
    }
    for (int i = 0; i < m; ++i) {
      const double px = predicted_[i].x, py = predicted_[i].y;
      const double slope = weight_[i] * factor;  // bound = slope * (dx^2 + dy^2)
      double best = kInfinity;
      int best_j = 0;
      // A key vertex whose bound already exceeds the best cost cannot beat it nor tie
      // it: skipped without computing its placement.
      auto consider = [&](int k, double dx) {
        const double dy = ys_[k] - py;
        if (slope * (dx * dx + dy * dy) > best) return;
        const int j = by_x_[k];
        const double c = place(i, j);
        if (c < best || (c == best && j < best_j)) { best = c; best_j = j; }
      };
      int right = static_cast<int>(std::lower_bound(xs_.begin(), xs_.end(), px) - xs_.begin());
      int left = right - 1;
      while (left >= 0 || right < n) {
        const double dl = left >= 0 ? px - xs_[left] : kInfinity;
        const double dr = right < n ? xs_[right] - px : kInfinity;
        const bool go_left = dl <= dr;
        const double dx = go_left ? dl : dr;
        if (slope * dx * dx > best) break;  // the nearer side is past the bound, so both are
        consider(go_left ? left-- : right++, dx);
      }
      nearest_[i] = best_j;
      nearest_cost_[i] = best;
    }
  }

  // The jumps allowed into each unwrapped key position t = 0..n: predecessor positions
  // s in [t - window, t), increasing, in jump_from_[jump_begin_[t] .. jump_begin_[t + 1]);
  // jump_reach_[s]: the farthest position s may jump to.
  // A jump of one key edge is always allowed; a longer one only when the key vertices
  // strictly between lie within skip_tolerance of the chord s-t.
  void buildJumps(int n, int window) {
    jump_begin_.assign(n + 2, 0);
    jump_from_.clear();
    jump_reach_.resize(n + 1);
    for (int t = 0; t <= n; ++t) jump_reach_[t] = t;
    // pointSegmentDistance(...) <= tolerance without its square root: squared distances
    // clearly on either side of the squared tolerance decide alone (the margin dwarfs
    // the rounding of the root and of the square), the rare rest as before.
    const double tolerance = params_.skip_tolerance;
    const bool squares = tolerance >= 0.0 && tolerance < 1e150;
    // Otherwise (negative, huge, NaN) every distance takes the exact test.
    const double inside2 = squares ? tolerance * tolerance * (1.0 - 1e-12) : -1.0;
    const double outside2 = squares ? tolerance * tolerance * (1.0 + 1e-12) : std::numeric_limits<double>::infinity();
    auto within = [&](double d2) {
      if (d2 < inside2) return true;
      if (d2 > outside2) return false;
      return std::sqrt(d2) <= tolerance;
    };
    for (int t = 0; t <= n; ++t) {
      jump_begin_[t] = static_cast<int>(jump_from_.size());
      for (int s = std::max(0, t - window); s < t; ++s) {
        const Vec2 a = key_pos_[s], ab = key_pos_[t] - a;
        const double len2 = squaredNorm(ab);
        bool ok = true;
        for (int k = s + 1; k < t && ok; ++k) ok = within(segmentDistanceSquared(key_pos_[k], a, ab, len2));
        if (ok) {
          jump_from_.push_back(s);
          jump_reach_[s] = t;
        }
      }
    }
    jump_begin_[n + 1] = static_cast<int>(jump_from_.size());
  }

  const TutraceComplex& complex_;
  const UntangleParams& params_;
  std::vector<std::vector<Vec2>> normals_;  // [F] vertexNormals of each key cycle
  // Work buffers of step(), reused from frame to frame.
  std::vector<Vec2> predicted_, predicted_normal_;
  std::vector<double> weight_;
  std::vector<int> nearest_;
  std::vector<double> nearest_cost_;
  struct XKey {
    double x;
    int index;
  };
  std::vector<XKey> sort_buffer_;
  std::vector<int> by_x_;
  std::vector<double> xs_, ys_;
  std::vector<int> key_at_;
  std::vector<Vec2> key_pos_;
  std::vector<double> key_x_, key_y_, key_nx_, key_ny_;  // key positions and normals, apart for vector loads
  std::vector<double> here_;                            // [n + 1] the current row's placement costs
  std::vector<Vec2> row_pos_, row_normal_;
  std::vector<double> row_weight_;
  std::vector<int> jump_begin_, jump_from_, jump_reach_;
  std::vector<double> suffix_;  // [m] cheapest placements of the rows after r
  std::vector<int> centre_front_, centre_back_, lo_, hi_;
  std::vector<double> cost_;
  std::vector<int> back_;  // predecessor key position * 2, + 1 when in the same row (a split)
  std::vector<Cell> path_;
};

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
  Carrier carrier(complex, params);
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
  result.retired = detail::retireRedundant(result.cycle, complex, params.retire_tolerance, &result.retired_cycle);
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
