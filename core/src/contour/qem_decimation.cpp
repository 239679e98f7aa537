// Constrained 2-D QEM edge collapse (paper section 4.2; Garland and Heckbert 1997
// reduced to lines in the plane) of the crack-midpoint polygon, in two steps:
//  1. A linear pre-pass keeps only the ends of greedy straight runs (every skipped
//     point within 0.49 px of its chord, see straightRunVertices): on a 480p mask about
//     one crack midpoint in ten. Each vertex quadric starts as the length-weighted lines
//     of all the boundary edges its two edges stand for, i.e. what the full run would
//     have summed after collapsing the skipped, nearly free, points. When chords from
//     two sides of a thin part touch, the frame starts from the exactly collinear runs.
//  2. Edge collapse, cheapest first, while the constraints hold:
//   (a) both new edges are <= d_max (the paper's density constraint);
//   (b) every traced boundary point the new edges replace stays within err_max of them,
//       and the new vertex within err_max of the traced boundary (distances, see
//       eligible): checked against the boundary points themselves, so the pre-pass
//       costs no fidelity;
//   (c) the new edges touch no other edge of the polygon (grid of the current edges);
//   (d) at least 3 vertices, positive area, no zero-width spike.
// A collapse sums the two quadrics; the point is the quadric's clamped optimum (closed
// form 2x2 pseudo-inverse) or the 1-D optimum along the edge. Indexed priority queue,
// one entry per vertex, moved whenever a collapse changes that vertex's window. The
// constraints that depend only on the edge's window (density, folds) are checked when
// an entry is queued, the others only for the entry on top.
// Ties go to the lower vertex index, so the result is deterministic. Each fidelity check
// scans the O(d_max) boundary points the two new edges replace: O(n log n) for a
// perimeter of n cracks.
// The parts: straight_runs (the pre-pass), line_quadric.h (the quadrics),
// candidate_heap.h (the queue), segment_scan.h (the fidelity scans of (b)),
// edge_grid.h and segment_contact.h (the contact tests of (c) and the spikes of (d)).
#include "contour/qem_decimation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contour/candidate_heap.h"
#include "contour/edge_grid.h"
#include "contour/line_quadric.h"
#include "contour/segment_contact.h"
#include "contour/segment_scan.h"
#include "support/simd.h"
#include "contour/straight_runs.h"

namespace tutrace {

namespace {

using detail::CandidateHeap;
using detail::EdgeGrid;
using detail::foldsBack;
using detail::LineLookup;
using detail::LineTable;
using detail::Quadric;
using detail::SegmentScan;
using detail::sqrtNoErrno;
using detail::squaredSegmentDistance;
using detail::TouchTest;

// Pre-pass tolerance (px), capped at err_max / 4 so the decimator's choices stay its
// own. Crack midpoints of a digital line sit up to about 0.5 px off it, so the
// tolerance has to come close: on the real masks 0.4 px doubles the decimation's cost
// and 0.25 px keeps the same points as exact collinearity. Under 0.5 so that no chord
// can run down the middle of a 1 px wide part, 0.5 px from both its sides.
constexpr double kStraightRunTolerance = 0.49;

struct CollapseOptions {  // the two candidate points of an edge collapse, cheaper first
  Vec2 p[2];
  double cost[2] = {0.0, 0.0};
};

class Decimator {
 public:
  // Starts from the boundary points `kept` (increasing indices, the first 0): vertex i
  // sits on boundary point kept[i] and stands for the boundary points up to the next
  // kept one, so key_[i] = kept[i].
  Decimator(const Polygon& boundary, const std::vector<int>& kept, double d_max, double err_max)
      : orig_(boundary), n_(static_cast<int>(boundary.size())), vertices_(static_cast<int>(kept.size())),
        d_max_(d_max), err_max_(err_max), pos_(kept.size()), next_(kept.size()), prev_(kept.size()), key_(kept),
        quadric_(kept.size()), options_(kept.size()), option_(kept.size(), 0), alive_(kept.size(), 1),
        count_(vertices_), grid_(makeGrid(boundary, kept, d_max, err_max)), queue_(vertices_) {
    for (int i = 0; i < vertices_; ++i) {
      pos_[i] = orig_[static_cast<std::size_t>(key_[i])];
      next_[i] = (i + 1) % vertices_;
      prev_[i] = (i + vertices_ - 1) % vertices_;
    }
    area_ = signedArea(pos_);
    // Each vertex starts with the length-weighted lines of the boundary edges its two
    // adjacent edges stand for: the quadric the full run from the boundary polygon
    // would have summed after collapsing the skipped points into their neighbours.
    static const LineTable table;
    LineLookup lookup(table);
    const Vec2* o = orig_.data();
    for (int i = 0; i < vertices_; ++i) {
      const int end = i + 1 < vertices_ ? key_[i + 1] : n_;
      Quadric lines;
      // Boundary edges j -> j + 1 for j in [key_[i], end); only the last vertex's last
      // edge wraps (n - 1 -> 0).
      const int unwrapped = std::min(end, n_ - 1);
      for (int j = key_[i]; j < unwrapped; ++j) lines.addLine(o[j], lookup.of(o[j + 1] - o[j]));
      if (end == n_) lines.addLine(o[n_ - 1], lookup.of(o[0] - o[n_ - 1]));
      quadric_[i] += lines;
      quadric_[next_[i]] += lines;
      grid_.insert(i, pos_[i], pos_[next_[i]]);
    }
  }

  // The starting polygon touches itself (only possible when the pre-pass cut across
  // a thin part of the boundary): checks every pair of edges that share a grid cell,
  // in one order only (the contact test is symmetric, and edges that touch share a cell).
  bool startTouchesItself() {
    for (int i = 0; i < vertices_; ++i)
      if (foldsBack(pos_[next_[i]], pos_[i], pos_[next_[next_[i]]])) return true;
    // Crack midpoints are multiples of 0.5: below 2^24 every orientation of them is
    // exact, and so is TouchTest, which then never reports edges with disjoint
    // boxes (the test skipped for them).
    bool exact = true;
    for (int i = 0; i < vertices_ && exact; ++i)
      for (double c : {pos_[i].x, pos_[i].y})  // 2c an integer: below 2^25 an int conversion is trunc
        exact = exact && std::abs(c) <= 0x1p24 && 2.0 * c == static_cast<double>(static_cast<int>(2.0 * c));
    struct Box {
      Vec2 lo, hi;
    };
    std::vector<Box> boxes(exact ? static_cast<std::size_t>(vertices_) : 0);  // per edge
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Vec2 a = pos_[i], b = pos_[static_cast<std::size_t>(next_[i])];
      boxes[i] = {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    }
    // Pairs of edges that share a cell, each cell once (half the list walks of a query
    // per edge), lower edge first.
    return grid_.anyPair([&](int i, int e) {
      if (e < i) std::swap(i, e);
      const int i1 = next_[i], e1 = next_[e];
      if (e1 == i || e == i1) return false;  // neighbours
      if (exact) {
        const Box& p = boxes[static_cast<std::size_t>(i)];
        const Box& q = boxes[static_cast<std::size_t>(e)];
        if (p.hi.x < q.lo.x || q.hi.x < p.lo.x || p.hi.y < q.lo.y || q.hi.y < p.lo.y) return false;
      }
      return TouchTest(pos_[i], pos_[i1]).touches(pos_[e], pos_[e1]);
    });
  }

  Polygon run() {
    for (int v = 0; v < vertices_; ++v) {
      options_[v] = collapseOptions(v);
      queue(v, 0);
    }
    while (!queue_.empty() && count_ > 3) {
      const int v = queue_.top();
      const int option = option_[v];
      const Vec2 p = options_[v].p[option];
      // The costly constraints are checked when a candidate reaches the top, not when
      // it is queued: most entries move first (a neighbour collapses), and their checks
      // would be wasted. Fidelity depends only on the window (prev, v, w, next) the
      // entry was queued for; the area and crossing tests also depend on the rest of
      // the polygon, which is why they must wait until now anyway.
      int split = 0;
      if (!eligible(v, p, split) || crossesOthers(v, p)) {
        queue(v, option + 1);  // the costlier point, in its turn (or none after it)
        continue;
      }
      collapse(v, p, split);
    }
    // Output from the vertex with the lowest key, i.e. nearest the trace's start.
    int start = -1;
    for (int i = 0; i < vertices_; ++i)
      if (alive_[i] && (start < 0 || key_[i] < key_[start])) start = i;
    Polygon out;
    out.reserve(static_cast<std::size_t>(count_));
    int v = start;
    do {
      out.push_back(pos_[v]);
      v = next_[v];
    } while (v != start);
    return out;
  }

 private:
  static EdgeGrid makeGrid(const Polygon& boundary, const std::vector<int>& kept, double d_max, double err_max) {
    // The box of the starting vertices: they span the boundary's box to within the
    // pre-pass tolerance, at a tenth of the points. Any box would be correct (points
    // outside clamp to the border cells).
    Vec2 lo = boundary[static_cast<std::size_t>(kept.front())], hi = lo;
    for (int k : kept) {
      const Vec2 p = boundary[static_cast<std::size_t>(k)];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    // New points may sit up to err_max off the boundary; out-of-box points clamp to the
    // border cells anyway, so the margin only keeps those cells from crowding.
    Vec2 margin{err_max + 1.0, err_max + 1.0};
    double span = std::max(hi.x - lo.x, hi.y - lo.y) + 2.0 * margin.x;
    // Cells of about d_max, capped so a large d_max does not put the whole contour in
    // one cell (the few long edges then span several cells instead); the span / 4096
    // floor bounds the grid's size.
    double cell = std::max({std::min(d_max, 32.0), 1.0, span / 4096.0});
    return EdgeGrid(lo - margin, hi + margin, cell, kept.size());
  }

  // Queues collapsing edge (v, next[v]) into its candidate point `option` (or takes v
  // out of the queue), or into the other one when this one already breaks a constraint
  // that depends only on the window: that entry would only reach the top to be dropped.
  void queue(int v, int option) {
    const CollapseOptions& o = options_[v];
    for (; count_ > 3 && option < 2; ++option) {  // (d) keep a polygon
      if (option == 1 && o.p[1] == o.p[0]) break;  // nothing new to try
      if (!withinWindow(v, o.p[option])) continue;
      option_[v] = option;
      queue_.set(v, o.cost[option]);
      return;
    }
    queue_.erase(v);
  }

  // The quadric's optimum on the collapsed edge and the 1-D optimum along it.
  CollapseOptions collapseOptions(int v) const {
    const int w = next_[v];
    const Vec2 pv = pos_[v], pw = pos_[w];
    Quadric q = quadric_[v];
    q += quadric_[w];

    const Vec2 e = pw - pv;
    const double len2 = squaredNorm(e);
    CollapseOptions o;
    if (len2 <= 0.0) {
      o.p[0] = o.p[1] = pv;
    } else {
      // Unconstrained optimum, solved relative to the edge midpoint with a thresholded
      // pseudo-inverse: parallel lines give a singular A, and the minimum-norm solution
      // then stays near the edge instead of running off along the lines.
      const Vec2 mid = lerp(pv, pw, 0.5);
      const Vec2 g = q.halfGradient(mid);
      Vec2 p2 = mid + q.pseudoInverseTimes({-g.x, -g.y});
      // Clamp to the collapsed edge: the projection onto [v, w], and at most err_max off
      // it (the optimum may sit off the line, e.g. at the true corner of a rectangle).
      const double len = sqrtNoErrno(len2);
      const Vec2 normal{-e.y / len, e.x / len};
      double t = std::clamp(dot(p2 - pv, e) / len2, 0.0, 1.0);
      double off = std::isfinite(p2.x) && std::isfinite(p2.y) ? dot(p2 - pv, normal) : 0.0;
      off = std::clamp(off, -err_max_, err_max_);
      if (!std::isfinite(t)) t = 0.5;
      o.p[0] = pv + t * e + off * normal;
      // 1-D optimum along the segment: q(pv + t e) is a convex quadratic in t.
      const Vec2 ge = q.halfGradient(pv);
      const double slope = dot(e, ge);
      const double curvature = q.a11 * e.x * e.x + 2.0 * q.a12 * e.x * e.y + q.a22 * e.y * e.y;
      double t1 = curvature > 1e-300 ? std::clamp(-slope / curvature, 0.0, 1.0)
                                     : (slope > 0.0 ? 0.0 : (slope < 0.0 ? 1.0 : 0.5));
      o.p[1] = pv + t1 * e;
    }
    o.cost[0] = q.eval(o.p[0]);
    o.cost[1] = q.eval(o.p[1]);
    if (o.cost[1] < o.cost[0]) {
      std::swap(o.p[0], o.p[1]);
      std::swap(o.cost[0], o.cost[1]);
    }
    return o;
  }

  // Boundary point of an unrolled index in [0, 2n) (avoids % in the hot loops).
  Vec2 at(int j) const { return orig_[static_cast<std::size_t>(j >= n_ ? j - n_ : j)]; }

  // The cheap local constraints for moving edge (v, w) to p, checked before queueing.
  bool withinWindow(int v, Vec2 p) const {
    const int w = next_[v], a = prev_[v], b = next_[w];
    const Vec2 pa = pos_[a], pb = pos_[b];
    // (a) density: both new edges no longer than d_max.
    if (squaredNorm(pa - p) > d_max_ * d_max_ || squaredNorm(p - pb) > d_max_ * d_max_) return false;
    // (d) no zero-width spikes at the three vertices whose edges change.
    return !foldsBack(pa, pos_[prev_[a]], p) && !foldsBack(p, pa, pb) && !foldsBack(pb, p, pos_[next_[b]]);
  }

  // The other local constraints, (b) and (d)'s area, for moving edge (v, w) to p, and
  // the split key of the new vertex. withinWindow(v, p) holds (checked when queued).
  bool eligible(int v, Vec2 p, int& split) {
    const int w = next_[v], a = prev_[v], b = next_[w];
    const Vec2 pa = pos_[a], pb = pos_[b];
    // Orientation and non-degeneracy: the area must stay positive (area_ changes with
    // every collapse, so this waits until the entry comes out of the queue).
    const double new_area =
        area_ + 0.5 * (cross(pa, p) + cross(p, pb) - cross(pa, pos_[v]) - cross(pos_[v], pos_[w]) - cross(pos_[w], pb));
    if (!(new_area > 0.0)) return false;

    // (b) fidelity. The paper thresholds the contraction (quadric) error, but the
    // quadric sums squared distances over every line merged so far and so grows with
    // each collapse; we threshold a distance instead: every traced boundary point the new
    // edges replace (keys [key[a], key[b]) ) must lie within err_max of the new edge it
    // is assigned to, the assignment being a contiguous split at the new vertex's key.
    // This keeps the invariant "every boundary point is within err_max of its edge" for
    // the whole run. The new vertex itself must also lie within err_max of the boundary.
    const int ka = key_[a];
    int kb = key_[b];
    if (kb <= ka) kb += n_;
    const double err2 = err_max_ * err_max_;  // the loops compare squared distances
    // Both scans stop at the first point too far from their edge: that point bounds the
    // split, and most candidates that fail, fail within a few points.
    // prefix_[j - ka]: max distance to (a, p) over [ka, j], for j in [ka, hi).
    // suffix_[j - ka]: max distance to (p, b) over [j, kb), for j in [lo, kb). Only
    // entries written by this call are read, so the buffers only grow (no refill).
    if (prefix_.size() <= static_cast<std::size_t>(kb - ka)) {
      prefix_.resize(static_cast<std::size_t>(kb - ka) + 1);
      suffix_.resize(static_cast<std::size_t>(kb - ka) + 1);
    }
    int hi = ka;  // [ka, hi) within err_max of (a, p); point kb - 1 always goes to (p, b)
    int lo = kb;  // [lo, kb) within err_max of (p, b); point ka always goes to (a, p)
    const SegmentScan to_a{pa, p - pa, squaredNorm(p - pa), err2}, to_b{p, pb - p, squaredNorm(pb - p), err2};
    if (to_a.len2 > 0.0 && to_b.len2 > 0.0) {
      // The scans cover [ka, kb - 1) and [ka + 1, kb) in unrolled indices, each in two
      // pieces: below n_, and from n_ on (the boundary's start again).
      const Vec2* points = orig_.data();
      double run = 0.0;
      const int wrap_a = std::min(kb - 1, n_);
      hi += to_a.leading(points + ka, wrap_a - ka, run, prefix_.data());
      if (hi == wrap_a && kb - 1 > wrap_a) hi += to_a.leading(points, kb - 1 - n_, run, prefix_.data() + (n_ - ka));
      if (hi == ka) return false;  // point ka always goes to (a, p)
      // Splits end at min(hi, kb - 1): if that point is already too far from (p, b),
      // the scan below would stop above it and no split would remain.
      if (to_b.distance2(at(std::min(hi, kb - 1))) > err2) return false;
      run = 0.0;
      const int wrap_b = std::min(kb, n_);
      if (kb > wrap_b) lo -= to_b.trailing(points, kb - n_, run, suffix_.data() + (n_ - ka));
      if (lo == wrap_b) lo -= to_b.trailing(points + (ka + 1), wrap_b - (ka + 1), run, suffix_.data() + 1);
    } else {  // a point-sized edge: the general distance
      for (double run = 0.0; hi < kb - 1; ++hi) {
        const double d2 = squaredSegmentDistance(at(hi), pa, p);
        if (d2 > err2) break;
        run = std::max(run, d2);
        prefix_[static_cast<std::size_t>(hi - ka)] = run;
      }
      if (hi == ka) return false;  // point ka always goes to (a, p)
      for (double run = 0.0; lo > ka + 1; --lo) {
        const double d2 = squaredSegmentDistance(at(lo - 1), p, pb);
        if (d2 > err2) break;
        run = std::max(run, d2);
        suffix_[static_cast<std::size_t>(lo - 1 - ka)] = run;
      }
    }
    const int first = std::max(lo, ka + 1), last = std::min(hi, kb - 1);
    if (first > last) return false;  // no split keeps both edges within err_max
    // Edge (a, p) takes [ka, s), edge (p, b) takes [s, kb): the split s with the least
    // error, ties (within 1e-12, common on straight runs) to the one nearest the new
    // vertex. The first candidate is taken as is; a gap is computed only for a tie.
    const auto error = [&](int s) {
      return std::max(prefix_[static_cast<std::size_t>(s - 1 - ka)], suffix_[static_cast<std::size_t>(s - ka)]);
    };
    int best = first;
    double best_err = error(first), best_gap = squaredNorm(at(first) - p);
    double below = best_err - 1e-12, tie = best_err + 1e-12;  // the thresholds of best_err
    for (int s = first + 1; s <= last; ++s) {
      const double err = error(s);
      if (!(err < below) && !(err <= tie)) continue;
      const double gap = squaredNorm(at(s) - p);
      if (err < below || gap < best_gap) {
        best_err = err;
        best_gap = gap;
        best = s;
        below = best_err - 1e-12;
        tie = best_err + 1e-12;
      }
    }
    // The new vertex near the traced boundary: usually next to the split point, so
    // those two cracks go first.
    auto near = [&](int j) { return squaredSegmentDistance(p, at(j), at(j + 1)) <= err2; };
    bool vertex_near = near(best - 1) || near(best);
    for (int j = ka; !vertex_near && j < kb; ++j) vertex_near = near(j);
    if (!vertex_near) return false;
    split = best % n_;
    return true;
  }

  // (c) The new edges (a, p) and (p, b) touch an edge of the polygon other than the
  // three they replace and their two neighbours (checked by foldsBack).
  bool crossesOthers(int v, Vec2 p) {
    const int w = next_[v], a = prev_[v], b = next_[w];
    const Vec2 ends[2][2] = {{pos_[a], p}, {p, pos_[b]}};
    const int shared[2] = {a, b};
    for (int k = 0; k < 2; ++k) {
      const Vec2 s0 = ends[k][0], s1 = ends[k][1];
      const TouchTest touch(s0, s1);
      const int keep = shared[k];
      if (grid_.any(s0, s1, [&](int e) {
            if (e == a || e == v || e == w) return false;  // replaced by the new edges
            const int e1 = next_[e];
            if (e == keep || e1 == keep) return false;  // adjacent: shares a vertex, see foldsBack
            return touch.touches(pos_[e], pos_[e1]);
          }))
        return true;
    }
    return false;
  }

  void collapse(int v, Vec2 p, int split) {
    const int w = next_[v], a = prev_[v], b = next_[w];
    grid_.remove(a);
    grid_.remove(v);
    grid_.remove(w);
    area_ += 0.5 * (cross(pos_[a], p) + cross(p, pos_[b]) - cross(pos_[a], pos_[v]) - cross(pos_[v], pos_[w]) -
                    cross(pos_[w], pos_[b]));
    pos_[v] = p;
    key_[v] = split;
    quadric_[v] += quadric_[w];
    next_[v] = b;
    prev_[b] = v;
    alive_[w] = 0;
    queue_.erase(w);
    --count_;
    grid_.insert(a, pos_[a], pos_[v]);
    grid_.insert(v, pos_[v], pos_[b]);
    // The changed edges (a, v) and (v, b) get new candidate points; those of the other
    // edges stay valid (same ends, same quadrics). The edges whose window (prev, v, w,
    // next) changed, keyed prev[a], a, v, b, are queued again.
    options_[a] = collapseOptions(a);
    options_[v] = collapseOptions(v);
    const int touched[4] = {prev_[a], a, v, b};
    for (int i = 0; i < 4; ++i)
      if (std::find(touched, touched + i, touched[i]) == touched + i) queue(touched[i], 0);  // once each (tiny polygons)
  }

  const Polygon& orig_;
  int n_;         // boundary points
  int vertices_;  // starting vertices
  double d_max_, err_max_;
  std::vector<Vec2> pos_;
  std::vector<int> next_, prev_;
  // key_[v]: index into the boundary such that boundary points [key_[v], key_[next_[v]])
  // (cyclic) are assigned to edge (v, next_[v]); strictly increasing along the polygon.
  std::vector<int> key_;
  std::vector<Quadric> quadric_;
  std::vector<CollapseOptions> options_;  // per vertex: the candidate points of its edge
  std::vector<int> option_;               // per queued vertex: which of them is queued
  std::vector<char> alive_;
  int count_;
  double area_ = 0.0;
  EdgeGrid grid_;
  CandidateHeap queue_;
  std::vector<double> prefix_, suffix_;  // eligible's distance maxima, kept to avoid allocations
};


}  // namespace

Polygon decimateBoundaryQem(const Polygon& boundary, double d_max, double err_max) {
  if (boundary.size() < 4) return boundary;
  // Pre-pass: start from the ends of the boundary's straight runs instead of every
  // crack midpoint. Most collapses of the full run only merge nearly collinear points
  // (cost about 0); skipping them keeps the cost of the rest, since each vertex quadric
  // still sums the lines of every boundary edge it stands for.
  const double tolerance = std::min(kStraightRunTolerance, 0.25 * err_max);
  std::vector<int> kept = straightRunVertices(boundary, tolerance, d_max);
  if (kept.size() >= 4) {
    Decimator decimator(boundary, kept, d_max, err_max);
    if (!decimator.startTouchesItself()) return decimator.run();
  }
  // A chord cut across a thin part: exactly collinear points only (the same polygon).
  kept = straightRunVertices(boundary, 0.0, d_max);
  if (kept.size() < 4) {  // not reached for crack midpoints (no three consecutive turns)
    kept.resize(boundary.size());
    for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = static_cast<int>(i);
  }
  Decimator decimator(boundary, kept, d_max, err_max);
  return decimator.run();
}

}  // namespace tutrace
