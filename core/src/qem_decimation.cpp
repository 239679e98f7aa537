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
#include "qem_decimation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "simd.h"

namespace tutrace {

namespace {

// std::sqrt without the errno branch GCC adds to each call unless -fno-math-errno (a
// compare and a jump in the hot loops): sqrtsd itself, the same correctly rounded
// result. Only a negative argument differs, in the sign of its NaN, which is never read.
inline double sqrtNoErrno(double x) {
#if TUTRACE_SSE2
  const __m128d v = _mm_set_sd(x);
  return _mm_cvtsd_f64(_mm_sqrt_sd(v, v));
#else
  return std::sqrt(x);
#endif
}

// Pre-pass tolerance (px), capped at err_max / 4 so the decimator's choices stay its
// own. Crack midpoints of a digital line sit up to about 0.5 px off it, so the
// tolerance has to come close: on the real masks 0.4 px doubles the decimation's cost
// and 0.25 px keeps the same points as exact collinearity. Under 0.5 so that no chord
// can run down the middle of a 1 px wide part, 0.5 px from both its sides.
constexpr double kStraightRunTolerance = 0.49;

// The part of an edge's weighted line quadric that depends only on the edge vector d:
// the unit normal n, the weight w = |d| (the edge length) and the products w n_i n_j.
struct LineTerms {
  bool empty = true;  // d = 0: no line
  double nx = 0.0, ny = 0.0, w = 0.0, w_nx = 0.0, w_ny = 0.0, a11 = 0.0, a12 = 0.0, a22 = 0.0;

  LineTerms() = default;
  explicit LineTerms(Vec2 d) {
    w = norm(d);
    if (w <= 0.0) return;
    empty = false;
    nx = -d.y / w;
    ny = d.x / w;
    w_nx = w * nx;
    w_ny = w * ny;
    a11 = w_nx * nx;
    a12 = w_nx * ny;
    a22 = w_ny * ny;
  }
};

// Edges between crack midpoints are one of 8 vectors with components in {0, +-0.5, +-1}:
// their terms come from a table (no sqrt or division per boundary edge), built by the
// same expressions, so the quadrics are the same to the bit. Other vectors: computed
// (see LineLookup).
class LineTable {
 public:
  LineTable() {
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) terms_[static_cast<std::size_t>(5 * i + j)] = LineTerms({0.5 * (i - 2), 0.5 * (j - 2)});
  }
  // The table's entry for d, or nullptr.
  const LineTerms* find(Vec2 d) const {
    const double u = 2.0 * d.x + 2.0, v = 2.0 * d.y + 2.0;  // exact for half-integers
    if (u >= 0.0 && u <= 4.0 && v >= 0.0 && v <= 4.0) {
      const int i = static_cast<int>(u), j = static_cast<int>(v);
      if (i == u && j == v) return &terms_[static_cast<std::size_t>(5 * i + j)];
    }
    return nullptr;
  }

 private:
  std::array<LineTerms, 25> terms_;
};

// The terms of the edges along a polygon: consecutive edges mostly repeat their vector
// (straight runs) or alternate between two (a digital line of any slope steps along
// two vectors), so the last two table entries are tried first. Equal vectors (== also
// equates -0 and +0, as the table's index does) have the same entry; computed terms
// are not reused.
class LineLookup {
 public:
  explicit LineLookup(const LineTable& table) : table_(table) {}
  const LineTerms& of(Vec2 d) {
    if (d.x == recent_[0].d.x && d.y == recent_[0].d.y) return *recent_[0].terms;
    if (d.x == recent_[1].d.x && d.y == recent_[1].d.y) {
      std::swap(recent_[0], recent_[1]);
      return *recent_[0].terms;
    }
    const LineTerms* found = table_.find(d);
    if (found != nullptr) {
      recent_[1] = recent_[0];
      recent_[0] = {d, found};
      return *found;
    }
    other_ = LineTerms(d);
    return other_;
  }

 private:
  static constexpr Vec2 kNoEntry{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  struct Entry {
    Vec2 d;  // the vector of terms (NaN: equal to none)
    const LineTerms* terms;
  };
  const LineTable& table_;
  Entry recent_[2] = {{kNoEntry, nullptr}, {kNoEntry, nullptr}};  // the last used first
  LineTerms other_;
};

// Sum of squared distances to weighted lines: q(p) = p^T A p + 2 b^T p + c.
struct Quadric {
  double a11 = 0.0, a12 = 0.0, a22 = 0.0, b1 = 0.0, b2 = 0.0, c = 0.0;

  // The line through p along an edge with terms t, weighted by the edge length.
  void addLine(Vec2 p, const LineTerms& t) {
    if (t.empty) return;
    const double c0 = -(t.nx * p.x + t.ny * p.y);
    a11 += t.a11;
    a12 += t.a12;
    a22 += t.a22;
    b1 += t.w_nx * c0;
    b2 += t.w_ny * c0;
    c += t.w * c0 * c0;
  }
  Quadric& operator+=(const Quadric& o) {
    a11 += o.a11; a12 += o.a12; a22 += o.a22; b1 += o.b1; b2 += o.b2; c += o.c;
    return *this;
  }
  double eval(Vec2 p) const {
    double v = a11 * p.x * p.x + 2.0 * a12 * p.x * p.y + a22 * p.y * p.y + 2.0 * (b1 * p.x + b2 * p.y) + c;
    return std::max(v, 0.0);  // rounding can dip below the true minimum of 0
  }
  // Gradient / 2 at p: A p + b.
  Vec2 halfGradient(Vec2 p) const { return {a11 * p.x + a12 * p.y + b1, a12 * p.x + a22 * p.y + b2}; }
  // A^+ r with the eigenvalues of A below 1e-6 of the largest treated as zero (what a
  // thresholded SVD gives; A is symmetric, so its eigen-decomposition is its SVD and
  // has a closed form in 2-D).
  Vec2 pseudoInverseTimes(Vec2 r) const {
    const double mean = 0.5 * (a11 + a22), half_diff = 0.5 * (a11 - a22);
    const double radius = sqrtNoErrno(half_diff * half_diff + a12 * a12);
    const double l1 = mean + radius, l2 = mean - radius;  // l1 >= l2
    const double largest = std::max(std::abs(l1), std::abs(l2));
    if (!(largest > 0.0)) return {0.0, 0.0};
    // Unit eigenvector of l1, from whichever of two parallel forms is better conditioned.
    Vec2 u = half_diff >= 0.0 ? Vec2{half_diff + radius, a12} : Vec2{a12, radius - half_diff};
    const double u_len = sqrtNoErrno(u.x * u.x + u.y * u.y);  // norm(u)
    u = u_len > 0.0 ? (1.0 / u_len) * u : Vec2{1.0, 0.0};  // radius 0: A = l1 I
    const Vec2 u2{-u.y, u.x};
    const double threshold = 1e-6 * largest;
    Vec2 x{0.0, 0.0};
    if (std::abs(l1) > threshold) x = x + (dot(u, r) / l1) * u;
    if (std::abs(l2) > threshold) x = x + (dot(u2, r) / l2) * u2;
    return x;
  }
};

int orientation(Vec2 a, Vec2 b, Vec2 c) {
  double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

bool onSegment(Vec2 p, Vec2 a, Vec2 b) {  // p collinear with [a, b]: inside its box?
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segment intersection with [a, b]: any contact counts (stricter than a proper
// crossing, so the decimated polygon never even touches itself). b - a is computed once
// for the many segments tested against one new edge.
class TouchTest {
 public:
  TouchTest(Vec2 a, Vec2 b) : a_(a), b_(b), ab_(b - a) {}
  // The contact tests are those of the symmetric form (o1 * o2 < 0 && o3 * o4 < 0, or
  // an endpoint with orientation 0 inside the other segment's box), evaluated lazily:
  // most pairs from a grid cell fail on o1, o2 and a box test.
  bool touches(Vec2 c, Vec2 d) const {
    const int o1 = side(c), o2 = side(d);  // orientation(a, b, c), orientation(a, b, d)
    if (o1 * o2 < 0) {  // c, d strictly on both sides of ab; o1, o2 nonzero
      const int o3 = orientation(c, d, a_), o4 = orientation(c, d, b_);
      return o3 * o4 < 0 || (o3 == 0 && onSegment(a_, c, d)) || (o4 == 0 && onSegment(b_, c, d));
    }
    return (o1 == 0 && onSegment(c, a_, b_)) || (o2 == 0 && onSegment(d, a_, b_)) ||
           (onSegment(a_, c, d) && orientation(c, d, a_) == 0) || (onSegment(b_, c, d) && orientation(c, d, b_) == 0);
  }

 private:
  int side(Vec2 c) const {
    const double v = cross(ab_, c - a_);
    return (v > 0.0) - (v < 0.0);
  }
  Vec2 a_, b_, ab_;
};

// Squared distance from p to [a, b]; squared so the hot loop avoids hypot.
double squaredSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double len2 = squaredNorm(ab);
  const double t = len2 > 0.0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return squaredNorm(ap - t * ab);
}

// The fidelity scans: squared distances of consecutive boundary points to one segment
// [a, a + ab] (len2 = |ab|^2 > 0), taken in order while they stay <= err2, each point's
// running maximum written out. Two points at a time with SSE2: the same operations per
// lane as squaredSegmentDistance (max/min clamp t like std::clamp, except t = -0 becomes
// +0, which squares to the same distance), so the same bits. The maxima are of
// non-negative numbers and so do not depend on the order; maxpd(d, run) keeps run for
// a NaN d, as std::max(run, d) does.
struct SegmentScan {
  Vec2 a, ab;
  double len2, err2;

  double distance2(Vec2 p) const {
    const Vec2 ap = p - a;
    const double t = std::clamp(dot(ap, ab) / len2, 0.0, 1.0);
    return squaredNorm(ap - t * ab);
  }

  // Forward over pts[0, count): the number k of leading points within err2; out[i] =
  // max(run, their distances up to i) for i < k, and run becomes the last of them.
  int leading(const Vec2* pts, int count, double& run, double* out) const {
    int i = 0;
#if TUTRACE_SSE2
    const Lanes s = lanes();
    __m128d m = _mm_set1_pd(run);
    for (; i + 2 <= count; i += 2) {
      const __m128d d2 = s.distance2(pts + i);  // lanes: points i, i + 1
      const int over = _mm_movemask_pd(_mm_cmpgt_pd(d2, s.err2));
      // lanes max(run, d_i), max(run, d_i, d_i+1)
      const __m128d first = _mm_max_pd(_mm_unpacklo_pd(d2, d2), m);
      const __m128d maxima = _mm_max_pd(_mm_unpackhi_pd(_mm_setzero_pd(), d2), first);
      if (over != 0) {
        if ((over & 1) == 0) {  // point i within, point i + 1 not
          _mm_store_sd(out + i, maxima);
          m = maxima;
          ++i;
        }
        run = _mm_cvtsd_f64(m);
        return i;
      }
      _mm_storeu_pd(out + i, maxima);
      m = _mm_unpackhi_pd(maxima, maxima);
    }
    run = _mm_cvtsd_f64(m);
#endif
    for (; i < count; ++i) {
      const double d2 = distance2(pts[i]);
      if (d2 > err2) break;
      run = std::max(run, d2);
      out[i] = run;
    }
    return i;
  }

  // Backward over pts[0, count), from the last: the number k of trailing points within
  // err2; out[i] = max(run, their distances from the last down to i) for i >= count - k.
  int trailing(const Vec2* pts, int count, double& run, double* out) const {
    int i = count;
#if TUTRACE_SSE2
    const Lanes s = lanes();
    __m128d m = _mm_set1_pd(run);
    for (; i >= 2; i -= 2) {
      const __m128d d2 = s.distance2(pts + i - 2);  // lanes: points i - 2, i - 1
      const int over = _mm_movemask_pd(_mm_cmpgt_pd(d2, s.err2));
      // lanes max(run, d_i-1, d_i-2), max(run, d_i-1)
      const __m128d last = _mm_max_pd(_mm_unpackhi_pd(d2, d2), m);
      const __m128d maxima = _mm_max_pd(_mm_unpacklo_pd(d2, _mm_setzero_pd()), last);
      if (over != 0) {
        if ((over & 2) == 0) {  // point i - 1 within, point i - 2 not
          _mm_storeh_pd(out + i - 1, maxima);
          m = _mm_unpackhi_pd(maxima, maxima);
          --i;
        }
        run = _mm_cvtsd_f64(m);
        return count - i;
      }
      _mm_storeu_pd(out + i - 2, maxima);
      m = _mm_unpacklo_pd(maxima, maxima);
    }
    run = _mm_cvtsd_f64(m);
#endif
    for (; i > 0; --i) {
      const double d2 = distance2(pts[i - 1]);
      if (d2 > err2) break;
      run = std::max(run, d2);
      out[i - 1] = run;
    }
    return count - i;
  }

 private:
#if TUTRACE_SSE2
  struct Lanes {
    __m128d ax, ay, abx, aby, len2, err2, zero, one;
    // Squared distances of pts[0] and pts[1], in that order.
    __m128d distance2(const Vec2* pts) const {
      const __m128d p0 = _mm_loadu_pd(&pts[0].x), p1 = _mm_loadu_pd(&pts[1].x);
      const __m128d apx = _mm_sub_pd(_mm_unpacklo_pd(p0, p1), ax), apy = _mm_sub_pd(_mm_unpackhi_pd(p0, p1), ay);
      __m128d t = _mm_div_pd(_mm_add_pd(_mm_mul_pd(apx, abx), _mm_mul_pd(apy, aby)), len2);
      t = _mm_min_pd(_mm_max_pd(t, zero), one);
      const __m128d dx = _mm_sub_pd(apx, _mm_mul_pd(t, abx)), dy = _mm_sub_pd(apy, _mm_mul_pd(t, aby));
      return _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
    }
  };
  Lanes lanes() const {
    return {_mm_set1_pd(a.x),   _mm_set1_pd(a.y),   _mm_set1_pd(ab.x),  _mm_set1_pd(ab.y),
            _mm_set1_pd(len2), _mm_set1_pd(err2), _mm_setzero_pd(), _mm_set1_pd(1.0)};
  }
#endif
};

// Edges (s, u) and (s, w) sharing s fold onto each other (a zero-width spike).
bool foldsBack(Vec2 s, Vec2 u, Vec2 w) {
  Vec2 du = u - s, dw = w - s;
  const double scale2 = squaredNorm(du) * squaredNorm(dw);
  if (scale2 <= 0.0) return true;
  if (!(dot(du, dw) > 0.0)) return false;  // tested first: the cheaper, usually failing half
  const double c = cross(du, dw);
  return c * c <= 1e-24 * scale2;  // angle below ~1e-12 rad
}

// Uniform grid over the current edges (keyed by their first vertex), each edge listed in
// every cell its bounding box overlaps. Edges never exceed d_max, so with cells of about
// d_max an edge touches at most 2 x 2 cells and every lookup stays local. A cell is a
// doubly linked list of nodes from one pool (no allocation per cell), and the nodes of
// one edge are chained too, so removing an edge unlinks them without finding its cells
// or searching them. The queries only ask whether any listed edge passes a test, so the
// order within a cell is free.
class EdgeGrid {
 public:
  EdgeGrid(Vec2 lo, Vec2 hi, double cell, std::size_t keys)
      : lo_(lo), cell_(cell), first_(keys, kNone) {
    columns_ = std::max(1, static_cast<int>((hi.x - lo.x) / cell) + 1);
    rows_ = std::max(1, static_cast<int>((hi.y - lo.y) / cell) + 1);
    head_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), kNone);
    nodes_.reserve(2 * keys);
  }
  void insert(int key, Vec2 a, Vec2 b) {
    int& first = first_[static_cast<std::size_t>(key)];
    forCells(a, b, [&](int cell) {
      int& head = head_[static_cast<std::size_t>(cell)];
      int node = free_;
      if (node != kNone) {
        free_ = nodes_[static_cast<std::size_t>(node)].next;
        nodes_[static_cast<std::size_t>(node)] = {key, head, -1 - cell, first};
      } else {
        node = static_cast<int>(nodes_.size());
        nodes_.push_back({key, head, -1 - cell, first});
      }
      if (head != kNone) nodes_[static_cast<std::size_t>(head)].prev = node;
      head = node;
      first = node;
      return false;
    });
  }
  void remove(int key) {
    int& first = first_[static_cast<std::size_t>(key)];
    for (int node = first; node != kNone;) {
      Node& n = nodes_[static_cast<std::size_t>(node)];
      (n.prev < 0 ? head_[static_cast<std::size_t>(-1 - n.prev)] : nodes_[static_cast<std::size_t>(n.prev)].next) = n.next;
      if (n.next != kNone) nodes_[static_cast<std::size_t>(n.next)].prev = n.prev;
      const int next_of_key = n.same_key;
      n.next = free_;
      free_ = node;
      node = next_of_key;
    }
    first = kNone;
  }
  // Calls f(key, other key) for every pair of edges listed in the same cell (a pair may
  // be seen more than once); stops and returns true as soon as f does.
  template <class F>
  bool anyPair(F f) const {
    for (int head : head_)
      for (int x = head; x != kNone; x = nodes_[static_cast<std::size_t>(x)].next)
        for (int y = nodes_[static_cast<std::size_t>(x)].next; y != kNone; y = nodes_[static_cast<std::size_t>(y)].next)
          if (f(nodes_[static_cast<std::size_t>(x)].key, nodes_[static_cast<std::size_t>(y)].key)) return true;
    return false;
  }
  // Calls f(key) for every edge in the cells under the box of [a, b] (an edge may be
  // seen more than once); stops and returns true as soon as f does.
  template <class F>
  bool any(Vec2 a, Vec2 b, F f) {
    return forCells(a, b, [&](int cell) {
      for (int node = head_[static_cast<std::size_t>(cell)]; node != kNone; node = nodes_[static_cast<std::size_t>(node)].next)
        if (f(nodes_[static_cast<std::size_t>(node)].key)) return true;
      return false;
    });
  }

 private:
  static constexpr int kNone = -1;
  struct Node {
    int key;
    int next;      // next node of the same cell (or of the free list)
    int prev;      // previous node of the same cell, or -1 - cell for the first
    int same_key;  // next node of the same edge
  };
  // Truncation instead of floor: they differ only below 0, which clamps to 0 either way.
  int column(double x) const { return std::clamp(static_cast<int>((x - lo_.x) / cell_), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>((y - lo_.y) / cell_), 0, rows_ - 1); }
  template <class F>
  bool forCells(Vec2 a, Vec2 b, F f) {
    int c0 = column(std::min(a.x, b.x)), c1 = column(std::max(a.x, b.x));
    int r0 = row(std::min(a.y, b.y)), r1 = row(std::max(a.y, b.y));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (f(r * columns_ + c)) return true;
    return false;
  }
  Vec2 lo_;
  double cell_;
  int columns_ = 1, rows_ = 1;
  std::vector<int> head_;   // per cell: its first node
  std::vector<Node> nodes_;
  int free_ = kNone;        // removed nodes, for reuse
  std::vector<int> first_;  // per key: the first of its nodes
};

struct CollapseOptions {  // the two candidate points of an edge collapse, cheaper first
  Vec2 p[2];
  double cost[2] = {0.0, 0.0};
};

// Min-heap of at most one queued collapse per vertex, keyed by (cost, vertex): the
// cheapest on top, ties to the lower vertex index, so the order is deterministic. An
// entry moves in place when its vertex's window changes (no stale entries to skip).
class CandidateHeap {
 public:
  explicit CandidateHeap(int vertices) : slot_(static_cast<std::size_t>(vertices), kAbsent) {
    heap_.reserve(static_cast<std::size_t>(vertices));
  }
  bool empty() const { return heap_.empty(); }
  int top() const { return heap_.front().v; }
  // Queues v at `cost`, or moves it there if already queued.
  void set(int v, double cost) {
    int& slot = slot_[static_cast<std::size_t>(v)];
    if (slot == kAbsent) {
      slot = static_cast<int>(heap_.size());
      heap_.push_back({cost, v});
    } else {
      // Same key (a neighbour's collapse changed only the window): no sift would move it.
      if (heap_[static_cast<std::size_t>(slot)].cost == cost) return;
      heap_[static_cast<std::size_t>(slot)].cost = cost;
    }
    siftDown(siftUp(slot));
  }
  void erase(int v) {
    const int slot = slot_[static_cast<std::size_t>(v)];
    if (slot == kAbsent) return;
    slot_[static_cast<std::size_t>(v)] = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (last.v == v) return;
    place(last, slot);
    siftDown(siftUp(slot));
  }

 private:
  static constexpr int kAbsent = -1;
  struct Entry {  // the key inline, so comparisons need no lookup
    double cost;
    int v;
  };
  // The same order as a.cost != b.cost ? a.cost < b.cost : a.v < b.v (NaN included),
  // with the usual case, different costs, on one compare.
  static bool before(const Entry& a, const Entry& b) { return a.cost < b.cost || (a.cost == b.cost && a.v < b.v); }
  void place(const Entry& e, int slot) {
    heap_[static_cast<std::size_t>(slot)] = e;
    slot_[static_cast<std::size_t>(e.v)] = slot;
  }
  int siftUp(int slot) {
    const Entry e = heap_[static_cast<std::size_t>(slot)];
    while (slot > 0) {
      const int parent = (slot - 1) / 2;
      if (!before(e, heap_[static_cast<std::size_t>(parent)])) break;
      place(heap_[static_cast<std::size_t>(parent)], slot);
      slot = parent;
    }
    place(e, slot);
    return slot;
  }
  void siftDown(int slot) {
    const Entry e = heap_[static_cast<std::size_t>(slot)];
    const int size = static_cast<int>(heap_.size());
    for (;;) {
      int child = 2 * slot + 1;
      if (child >= size) break;
      if (child + 1 < size && before(heap_[static_cast<std::size_t>(child) + 1], heap_[static_cast<std::size_t>(child)])) ++child;
      if (!before(heap_[static_cast<std::size_t>(child)], e)) break;
      place(heap_[static_cast<std::size_t>(child)], slot);
      slot = child;
    }
    place(e, slot);
  }
  std::vector<Entry> heap_;  // heap-ordered by before()
  std::vector<int> slot_;    // per vertex: its index in heap_, or kAbsent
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

namespace {

// straightRunVertices' cone of chord directions from the run's start: its clockwise and
// counterclockwise limits cw and ccw. Each test involves both limits the same way, so
// with SSE2 the limits are kept lane-wise as [cw.x, ccw.y] and [cw.y, ccw.x] and each
// test is one packed operation, with the scalar form's arithmetic in every lane.
class Cone {
 public:
#if TUTRACE_SSE2
  struct Direction {  // d = p - s, also swapped, and |d|^2
    __m128d d, swapped;
    double r2;
    Direction(Vec2 p, Vec2 s) : d(_mm_sub_pd(_mm_loadu_pd(&p.x), _mm_loadu_pd(&s.x))), swapped(_mm_shuffle_pd(d, d, 1)) {
      const __m128d squares = _mm_mul_pd(d, d);
      r2 = _mm_cvtsd_f64(_mm_add_sd(squares, _mm_unpackhi_pd(squares, squares)));  // squaredNorm(d)
    }
  };
#else
  struct Direction {
    Vec2 d;
    double r2;
    Direction(Vec2 p, Vec2 s) : d(p - s), r2(squaredNorm(d)) {}
  };
#endif
  // Limits from direction d turned clockwise and counterclockwise by angle a.
  void start(const Direction& d, double cos_a, double sin_a) { turn(d, cos_a, sin_a, first_, second_); }
  // cross(cw, d) >= 0 && cross(d, ccw) >= 0.
  bool contains(const Direction& d) const {
#if TUTRACE_SSE2
    const __m128d c = _mm_sub_pd(_mm_mul_pd(first_, d.swapped), _mm_mul_pd(second_, d.d));
    return _mm_movemask_pd(_mm_cmpge_pd(c, _mm_setzero_pd())) == 3;
#else
    return cross(first_, d.d) >= 0.0 && cross(d.d, second_) >= 0.0;
#endif
  }
  // Each limit moves to d's turned one if that is inside (cross(cw, cw') > 0,
  // cross(ccw', ccw) > 0); false if neither moves.
  bool narrow(const Direction& d, double cos_a, double sin_a) {
    Limits first, second;
    turn(d, cos_a, sin_a, first, second);
#if TUTRACE_SSE2
    const __m128d inside = _mm_cmpgt_pd(_mm_sub_pd(_mm_mul_pd(first_, second), _mm_mul_pd(second_, first)), _mm_setzero_pd());
    if (_mm_movemask_pd(inside) == 0) return false;
    first_ = _mm_or_pd(_mm_and_pd(inside, first), _mm_andnot_pd(inside, first_));
    second_ = _mm_or_pd(_mm_and_pd(inside, second), _mm_andnot_pd(inside, second_));
    return true;
#else
    const bool narrower_cw = cross(first_, first) > 0.0, narrower_ccw = cross(second, second_) > 0.0;
    if (narrower_cw) first_ = first;
    if (narrower_ccw) second_ = second;
    return narrower_cw || narrower_ccw;
#endif
  }
  // cross(cw, ccw) < 0.
  bool empty() const {
#if TUTRACE_SSE2
    const __m128d products = _mm_mul_pd(_mm_unpacklo_pd(first_, second_), _mm_unpackhi_pd(first_, second_));
    return _mm_cvtsd_f64(_mm_sub_sd(products, _mm_unpackhi_pd(products, products))) < 0.0;
#else
    return cross(first_, second_) < 0.0;
#endif
  }

 private:
#if TUTRACE_SSE2
  using Limits = __m128d;  // first: [cw.x, ccw.y], second: [cw.y, ccw.x]
  static void turn(const Direction& d, double cos_a, double sin_a, Limits& first, Limits& second) {
    const __m128d c = _mm_set1_pd(cos_a), s = _mm_set1_pd(sin_a);
    first = _mm_add_pd(_mm_mul_pd(d.d, c), _mm_mul_pd(d.swapped, s));
    second = _mm_sub_pd(_mm_mul_pd(d.swapped, c), _mm_mul_pd(d.d, s));
  }
#else
  using Limits = Vec2;  // first: cw, second: ccw
  static void turn(const Direction& d, double cos_a, double sin_a, Limits& first, Limits& second) {
    first = {d.d.x * cos_a + d.d.y * sin_a, d.d.y * cos_a - d.d.x * sin_a};
    second = {d.d.x * cos_a - d.d.y * sin_a, d.d.y * cos_a + d.d.x * sin_a};
  }
#endif
  Limits first_{}, second_{};
};

}  // namespace

std::vector<int> straightRunVertices(const Polygon& boundary, double tolerance, double max_length) {
  const int n = static_cast<int>(boundary.size());
  std::vector<int> kept;
  if (n == 0) return kept;
  kept.push_back(0);
  const double tolerance2 = tolerance * tolerance, max_length2 = max_length * max_length;
  // Greedy: from each kept point s, the run goes on while some chord from s stays
  // within `tolerance` of every point it skips. Those chords form a cone of directions
  // from s (each point p at distance r allows the directions within asin(tolerance / r)
  // of s -> p), narrowed point by point; the run ends at the last point whose own
  // direction was still inside the cone when it was reached. About linear time: the
  // scan past that point stops when the cone empties or at max_length.
  for (int s = 0;;) {
    const Vec2 ps = boundary[static_cast<std::size_t>(s)];
    Cone cone;
    bool bounded = false;
    double reach2 = 0.0;  // squared distance of the farthest point so far
    int end = s + 1;      // the next point is always reachable
    // Point j in (s, n): moves the end and narrows the cone; false when no chord gets
    // past j. The first point only starts the cone.
    const auto visit = [&](int j, bool first) {
      const Cone::Direction d(boundary[static_cast<std::size_t>(j)], ps);
      const double r2 = d.r2;
      if (!first) {
        if (r2 > max_length2) return false;
        // An end must be the farthest point so far: then every skipped point projects
        // inside the chord (the cone is narrower than 90 degrees each side) and its
        // distance to the chord's line is its distance to the chord.
        if (r2 >= reach2 && (!bounded || cone.contains(d))) end = j;
      }
      reach2 = std::max(reach2, r2);
      if (r2 > tolerance2) {  // nearer points allow every direction
        const double sin_a = tolerance / sqrtNoErrno(r2), cos_a = sqrtNoErrno(1.0 - sin_a * sin_a);
        if (!bounded) {
          cone.start(d, cos_a, sin_a);
          bounded = true;
        } else if (!cone.narrow(d, cos_a, sin_a)) {
          return true;  // an unchanged cone was not empty before either (the test below passed)
        }
        if (cone.empty()) return false;
      }
      return true;
    };
    bool open = s + 1 >= n || visit(s + 1, true);
    for (int j = s + 2; open && j < n; ++j) open = visit(j, false);
    if (open) {  // point n, the start again: a possible end, nothing beyond it
      const Cone::Direction d(boundary[0], ps);
      if (d.r2 <= max_length2 && d.r2 >= reach2 && (!bounded || cone.contains(d))) end = n;
    }
    if (end >= n) break;
    kept.push_back(end);
    s = end;
  }
  return kept;
}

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
