#include "curve/curve_crossings.h"

#include <algorithm>
#include <cmath>

namespace tutrace::detail {

namespace {

// The outline's flatness (AnimatedShape::outline): a check at any other would miss
// what it draws, or see what it does not.
constexpr double kDrawnFlatness = 0.02;
// Curved pieces nearer than this to a non-adjacent piece touch it: drawn with other
// rounding (another host, single precision) they may cross. Far above the rounding of
// pixel coordinates in double precision, far below anything a mask resolves.
constexpr double kContactPx = 1e-3;

double segmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segmentsCrossProperly(a, b, c, d)) return 0.0;
  return std::sqrt(std::min({pointSegmentDistanceSquared(a, c, d), pointSegmentDistanceSquared(b, c, d),
                             pointSegmentDistanceSquared(c, a, b), pointSegmentDistanceSquared(d, a, b)}));
}

// Edges whose boxes are farther apart than this cannot be within kContactPx, however
// their distance rounds.
constexpr double kApart = 2.0 * kContactPx;
// The reach of the candidate search: above kApart by far more than any rounding of
// coordinates under kFarthestControl, so it finds every pair the exact test passes.
constexpr double kSearchReach = 2.0 * kApart;

// A run of consecutive edges along which neither coordinate turns back: in its own
// order (or reversed) the edges' extents along either axis are sorted, each ending
// where the next begins.
struct MonotoneRun {
  int first = 0, last = 0;  // positions in the edge list, inclusive
  int x_sign = 0, y_sign = 0;
  Box box;
  bool retest = false;  // holds an edge whose pairs are tested
};

// The pairs of edges from runs a and b (b == a: each pair of its edges once) whose
// extents along the axis come within kSearchReach, as positions in the edge list:
// two sorted lists of touching intervals merged in one pass, over the stretch where
// the runs' own extents meet.
template <class Extent, class Pair>
void forEachNearPair(const MonotoneRun& a, const MonotoneRun& b, bool along_x, Extent&& extent, Pair&& pair) {
  const int a_count = a.last - a.first + 1, b_count = b.last - b.first + 1;
  auto position = [&](const MonotoneRun& run, int k) {
    return (along_x ? run.x_sign : run.y_sign) < 0 ? run.last - k : run.first + k;
  };
  auto low = [&](const MonotoneRun& run, int k) {
    double lo, hi;
    extent(position(run, k), along_x, lo, hi);
    return lo;
  };
  auto high = [&](const MonotoneRun& run, int k) {
    double lo, hi;
    extent(position(run, k), along_x, lo, hi);
    return hi;
  };
  // The first of a run's sorted edges whose extent ends at or after `from`.
  auto firstFrom = [&](const MonotoneRun& run, int count, double from) {
    int lo = 0, hi = count;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (high(run, mid) >= from) hi = mid;
      else lo = mid + 1;
    }
    return lo;
  };
  if (&a == &b) {
    // Within a run each edge starts where the one before ends, so it meets that one
    // only at their shared point (neither crossing there nor counted as touching):
    // the pairs start two edges on.
    for (int i = 0; i + 2 < a_count; ++i) {
      const double u_hi = high(a, i);
      for (int j = i + 2; j < a_count && low(a, j) <= u_hi + kSearchReach; ++j) pair(position(a, i), position(a, j));
    }
    return;
  }
  const double b_from = along_x ? b.box.min_x : b.box.min_y, b_to = along_x ? b.box.max_x : b.box.max_y;
  int i = firstFrom(a, a_count, b_from - kSearchReach);
  // Skipped: b's edges that end farther than the reach before a's current edge
  // starts, which stay behind for a's later edges (their extents are sorted too).
  int window = i < a_count ? firstFrom(b, b_count, low(a, i) - kSearchReach) : 0;
  for (; i < a_count; ++i) {
    const double u_lo = low(a, i), u_hi = high(a, i);
    if (u_lo > b_to + kSearchReach) break;
    while (window < b_count && high(b, window) < u_lo - kSearchReach) ++window;
    for (int j = window; j < b_count && low(b, j) <= u_hi + kSearchReach; ++j)
      pair(position(a, i), position(b, j));
  }
}

// Calls cross(i, j) for the pairs of non-adjacent edges of `flat` that cross properly
// (as findProperCrossings reports them), and touch(i, j) for those within kContactPx
// of each other of which one at least is `curved`, each pair once, of the pairs with an
// edge e for which retest(e) holds. For touching,
// edges joined through a run of zero-length ones (stacked anchors) count as adjacent:
// they share their point. Only edges of positive length are searched (a zero-length
// one crosses nothing), near pairs found between monotone runs whose boxes meet: a
// flattened curve has a few runs per segment, and any search that finds every pair
// within reach finds the same ones.
template <class Retest, class Cross, class Touch>
void forEachCrossingOrContact(const Polygon& flat, const std::vector<char>& curved, std::vector<int>& edges,
                              std::vector<MonotoneRun>& runs, Retest&& retest, Cross&& cross, Touch&& touch) {
  // The edges of positive length, each by its index in `flat`.
  edges.clear();
  const int count = static_cast<int>(flat.size());
  for (int e = 0; e < count; ++e)
    if (!(flat[e] == flat[(e + 1) % count])) edges.push_back(e);
  const int n = static_cast<int>(edges.size());
  if (n < 2) return;
  const bool crossings = count >= 4, contacts = n >= 4;  // below, neither query reports anything
  auto ends = [&](int k, Vec2& a, Vec2& b) {
    a = flat[edges[k]], b = flat[(edges[k] + 1) % count];
  };
  runs.clear();
  for (int k = 0; k < n; ++k) {
    Vec2 a, b;
    ends(k, a, b);
    const int x_sign = (b.x > a.x) - (b.x < a.x), y_sign = (b.y > a.y) - (b.y < a.y);
    MonotoneRun* run = runs.empty() ? nullptr : &runs.back();
    if (run && (x_sign == 0 || run->x_sign == 0 || x_sign == run->x_sign) &&
        (y_sign == 0 || run->y_sign == 0 || y_sign == run->y_sign)) {
      run->last = k;
      run->retest = run->retest || retest(edges[k]);
      if (run->x_sign == 0) run->x_sign = x_sign;
      if (run->y_sign == 0) run->y_sign = y_sign;
      run->box = {std::min(run->box.min_x, b.x), std::min(run->box.min_y, b.y), std::max(run->box.max_x, b.x),
                  std::max(run->box.max_y, b.y)};
      continue;
    }
    runs.push_back({k, k, x_sign, y_sign, {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)},
                    retest(edges[k])});
  }
  auto extent = [&](int k, bool along_x, double& lo, double& hi) {
    Vec2 a, b;
    ends(k, a, b);
    lo = along_x ? std::min(a.x, b.x) : std::min(a.y, b.y);
    hi = along_x ? std::max(a.x, b.x) : std::max(a.y, b.y);
  };
  auto test = [&](int i, int j) {
    if (i > j) std::swap(i, j);
    const int e = edges[i], f = edges[j];
    if (!retest(e) && !retest(f)) return;
    const Vec2 a = flat[e], b = flat[(e + 1) % count], p = flat[f], q = flat[(f + 1) % count];
    // Most near pairs are neighbours along the curve whose boxes are apart: they
    // neither cross (segmentsCrossProperly wants the boxes to meet) nor touch.
    if (std::min(p.x, q.x) - std::max(a.x, b.x) > kApart || std::min(a.x, b.x) - std::max(p.x, q.x) > kApart ||
        std::min(p.y, q.y) - std::max(a.y, b.y) > kApart || std::min(a.y, b.y) - std::max(p.y, q.y) > kApart)
      return;
    if (crossings && f != e + 1 && !(e == 0 && f == count - 1) && segmentsCrossProperly(a, b, p, q)) cross(e, f);
    if (!contacts || j == i + 1 || (i == 0 && j == n - 1)) return;
    if (!curved[e] && !curved[f]) return;
    if (segmentDistance(a, b, p, q) < kContactPx) touch(e, f);
  };
  auto join = [&](const MonotoneRun& a, const MonotoneRun& b) {
    // Along the axis the two runs spread over more: a run straight along the other
    // axis has all its extents alike along this one.
    const double spread_x = (a.box.max_x - a.box.min_x) + (b.box.max_x - b.box.min_x);
    const double spread_y = (a.box.max_y - a.box.min_y) + (b.box.max_y - b.box.min_y);
    forEachNearPair(a, b, spread_x >= spread_y, extent, test);
  };
  const int run_count = static_cast<int>(runs.size());
  for (int r = 0; r < run_count; ++r) {
    if (runs[r].retest) join(runs[r], runs[r]);
    for (int s = r + 1; s < run_count; ++s) {
      if (!runs[r].retest && !runs[s].retest) continue;
      const Box& x = runs[r].box;
      const Box& y = runs[s].box;
      if (y.min_x - x.max_x > kSearchReach || x.min_x - y.max_x > kSearchReach || y.min_y - x.max_y > kSearchReach ||
          x.min_y - y.max_y > kSearchReach)
        continue;
      join(runs[r], runs[s]);
    }
  }
}

// Farther than any frame is wide (px).
constexpr double kFarthestControl = 1e6;

// crossingSegments, testing only the pairs of flattened pieces with one in a segment
// `moved` marks (all where it is empty), reporting those found to `contact` and the
// count of pieces of positive length to `pieces`. Every segment is flattened: where a
// piece sits in the list decides which pieces are its neighbours.
template <class Contact>
std::vector<int> crossingSegmentsOf(const Polygon& controls, const std::vector<char>& moved, Contact&& contact,
                                    int& pieces) {
  const int m = static_cast<int>(controls.size() / 3);
  std::vector<int> segments;
  // The segment whose handle a control edge leaves or reaches (edge 3 i ends at anchor i).
  auto segmentOfControl = [m](int edge) { return edge % 3 == 0 ? (edge / 3 + m - 1) % m : edge / 3; };
  auto crossAt = [&](int i, int j) {
    contact(SegmentContact{segmentOfControl(i), segmentOfControl(j), true, true});
    for (int edge : {i, j}) segments.push_back(segmentOfControl(edge));
  };
  // Each moved segment's three edges tested against every edge cost more than the
  // whole polygon's query past a few.
  constexpr int kMovedForQuery = 4;
  const int moved_count = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  if (moved.empty() || moved_count > kMovedForQuery) {
    for (const Crossing& c : findProperCrossings(controls))
      if (moved.empty() || moved[segmentOfControl(c.edge_a)] || moved[segmentOfControl(c.edge_b)])
        crossAt(c.edge_a, c.edge_b);
  } else if (const int n = static_cast<int>(controls.size()); n >= 4) {
    // The pairs findProperCrossings reports with a moved edge, each once: every such
    // edge against every edge not adjacent, a moved one only from the lower of the two.
    auto to = [n](int i) { return i + 1 < n ? i + 1 : 0; };
    for (int e = 0; e < n; ++e) {
      if (!moved[segmentOfControl(e)]) continue;
      for (int g = 0; g < n; ++g) {
        if (g == e || (moved[segmentOfControl(g)] && g < e)) continue;
        const int i = std::min(e, g), j = std::max(e, g);
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
        const Vec2 a = controls[i], b = controls[to(i)], c = controls[j], d = controls[to(j)];
        if (segmentBoxesMeet(a, b, c, d) && segmentsCrossProperly(a, b, c, d)) crossAt(i, j);
      }
    }
  }
  // Buffers kept per thread: the keying checks a candidate by the thousand.
  thread_local Polygon flat;
  thread_local std::vector<int> segment_of;  // of each flattened edge
  thread_local std::vector<char> curved;     // the edge's segment has handles
  thread_local std::vector<int> edges;
  thread_local std::vector<MonotoneRun> runs;
  flat.clear(), segment_of.clear(), curved.clear();
  const int count = 3 * m;
  for (int i = 0; i < m; ++i) {
    const Vec2 p0 = controls[3 * i + 1], p1 = controls[3 * i + 2];
    const Vec2 p2 = controls[(3 * i + 3) % count], p3 = controls[(3 * i + 4) % count];
    appendFlattenedSegment(p0, p1, p2, p3, kDrawnFlatness, flat);
    segment_of.resize(flat.size(), i);
    curved.resize(flat.size(), !(p1 == p0 && p2 == p3));
  }
  forEachCrossingOrContact(
      flat, curved, edges, runs, [&](int edge) { return moved.empty() || moved[segment_of[edge]]; },
      [&](int e, int f) {
        contact(SegmentContact{segment_of[e], segment_of[f], true, true});
        for (int edge : {e, f}) segments.push_back(segment_of[edge]);
      },
      [&](int e, int f) {
        contact(SegmentContact{segment_of[e], segment_of[f], curved[e] != 0, curved[f] != 0});
        for (int edge : {e, f})
          if (curved[edge]) segments.push_back(segment_of[edge]);
      });
  pieces = static_cast<int>(edges.size());
  return segments;
}

// Every segment, for controls far off any frame.
bool absurdControls(const Polygon& controls, std::vector<int>& segments) {
  // A candidate key far off any frame (a least-squares fit through a near-singular
  // transform) counts as crossing everywhere: flattened, its loops would cross each
  // other millions of times.
  const bool absurd = std::any_of(controls.begin(), controls.end(), [](Vec2 p) {
    return !(std::abs(p.x) <= kFarthestControl && std::abs(p.y) <= kFarthestControl);
  });
  if (absurd)
    for (int i = 0; i < static_cast<int>(controls.size() / 3); ++i) segments.push_back(i);
  return absurd;
}

void sortUnique(std::vector<int>& segments) {
  std::sort(segments.begin(), segments.end());
  segments.erase(std::unique(segments.begin(), segments.end()), segments.end());
}

}  // namespace

std::vector<int> crossingSegments(const Polygon& controls) {
  std::vector<int> segments;
  if (absurdControls(controls, segments)) return segments;
  int pieces = 0;
  segments = crossingSegmentsOf(controls, {}, [](const SegmentContact&) {}, pieces);
  sortUnique(segments);
  return segments;
}

std::vector<int> crossingSegments(const Polygon& controls, CrossingCheck& last) {
  const int m = static_cast<int>(controls.size() / 3), count = 3 * m;
  std::vector<int> segments;
  if (absurdControls(controls, segments)) {
    last.reusable = false;
    return segments;
  }
  // A segment moved where any of its four controls did. One whose anchors meet may
  // flatten to nothing but its anchor, joining its neighbours' pieces: then every pair
  // is tested again.
  std::vector<char> moved;
  bool retest_all = !last.reusable || last.controls.size() != controls.size();
  if (!retest_all) {
    moved.assign(m, 0);
    bool any = false;
    for (int i = 0; i < m && !retest_all; ++i) {
      for (int k = 3 * i + 1; k <= 3 * i + 4; ++k)
        if (!(controls[k % count] == last.controls[k % count])) moved[i] = 1;
      if (!moved[i]) continue;
      any = true;
      retest_all = controls[3 * i + 1] == controls[(3 * i + 4) % count];
    }
    if (!any) return last.segments;
    if (retest_all) moved.clear();
  }
  // The pairs apart from the moved segments stand as found.
  if (retest_all) {
    last.contacts.clear();
  } else {
    std::erase_if(last.contacts, [&](const SegmentContact& c) { return moved[c.a] || moved[c.b]; });
  }
  std::size_t kept = last.contacts.size();
  auto keep = [&](const SegmentContact& c) { last.contacts.push_back(c); };
  int pieces = 0;
  segments = crossingSegmentsOf(controls, moved, keep, pieces);
  // Below four pieces no pair is tested at all, so none found before stands.
  if (pieces < 4 && !retest_all) {
    last.contacts.clear();
    kept = 0;
    segments = crossingSegmentsOf(controls, {}, keep, pieces);
  }
  for (std::size_t k = 0; k < kept; ++k) {
    const SegmentContact& c = last.contacts[k];
    if (c.flags_a) segments.push_back(c.a);
    if (c.flags_b) segments.push_back(c.b);
  }
  sortUnique(segments);
  last.reusable = pieces >= 4;
  last.controls = controls;
  last.segments = segments;
  return segments;
}

}  // namespace tutrace::detail
