// Paper untangling (section 6): path enumeration + Algorithm 1.
//
// Choices the paper leaves open, fixed here (and in docs/pipeline.md):
// - av_ref: the path with the most one-to-one temporal edges (the edge's source has
//   out-degree 1 and its target in-degree 1); ties -> lowest path id. Path ids follow
//   a depth-first enumeration from frame 0's key vertices in index order, successors in
//   index order, so the result is deterministic.
// - "Distance" of a candidate to an interval's bounds: for each frame the larger of the
//   two arc lengths (along the key cycle, in px) from the lower bound to the candidate
//   and from the candidate to the upper bound; the mid-point minimises its maximum over
//   frames (ties -> lowest id).
// - A child interval keeps the candidates lying inside its key interval on EVERY frame
//   (bounds included, so coincident key vertices are allowed); a candidate inside
//   neither child would cross the mid-point on some frame and is dropped.
// - An interval is stored with its span per frame (key edges from lower to upper bound)
//   because bounds that coincide on a frame may mean "nothing" or "the whole cycle":
//   only the initial [av_ref, av_ref] interval is whole.
#include "tutrace/untangle.h"

#include <algorithm>
#include <deque>
#include <limits>

#include "tutrace/error.h"

namespace tutrace {

std::int64_t countPaths(const TutraceComplex& complex, std::int64_t saturate_at) {
  const int frames = complex.frameCount();
  if (frames == 0) return 0;
  std::vector<std::int64_t> next(complex.cycleSize(frames - 1), 1);
  for (int f = frames - 2; f >= 0; --f) {
    std::vector<std::int64_t> current(complex.cycleSize(f), 0);
    for (int i = 0; i < complex.cycleSize(f); ++i)
      for (const TemporalEdge* e = complex.outBegin(f, i); e != complex.outEnd(f, i); ++e)
        current[i] = std::min(saturate_at, current[i] + next[e->to]);
    next.swap(current);
  }
  std::int64_t total = 0;
  for (std::int64_t c : next) total = std::min(saturate_at, total + c);
  return total;
}

std::int64_t pathCapForBudget(int frame_count, std::int64_t budget_bytes) {
  // A path is stored twice at most (generated set + output cycle), one int per frame,
  // plus a member-list slot, a link and a score.
  const std::int64_t per_path = 8LL * std::max(frame_count, 1) + 24;
  return std::max<std::int64_t>(1, budget_bytes / per_path);
}

namespace {

// Paths with at least one continuation to the last frame, enumerated depth first.
std::vector<int> enumeratePaths(const TutraceComplex& complex, std::int64_t path_count, const Progress& progress) {
  const int frames = complex.frameCount();
  // alive[f][i]: key vertex i of frame f lies on some complete path.
  std::vector<std::vector<char>> alive(frames);
  alive[frames - 1].assign(complex.cycleSize(frames - 1), 1);
  for (int f = frames - 2; f >= 0; --f) {
    alive[f].assign(complex.cycleSize(f), 0);
    for (int i = 0; i < complex.cycleSize(f); ++i)
      for (const TemporalEdge* e = complex.outBegin(f, i); e != complex.outEnd(f, i); ++e)
        if (alive[f + 1][e->to]) alive[f][i] = 1;
  }
  std::vector<int> paths;
  paths.reserve(static_cast<std::size_t>(path_count) * frames);
  std::vector<int> current(frames);
  std::vector<const TemporalEdge*> cursor(frames);
  for (int start = 0; start < complex.cycleSize(0); ++start) {
    if (!alive[0][start]) continue;
    if (progress.cancelled()) throw Cancelled{};
    current[0] = start;
    int depth = 0;
    if (frames > 1) cursor[0] = complex.outBegin(0, start);
    while (depth >= 0) {
      if (depth == frames - 1) {
        paths.insert(paths.end(), current.begin(), current.end());
        --depth;
        continue;
      }
      const TemporalEdge* end = complex.outEnd(depth, current[depth]);
      while (cursor[depth] != end && !alive[depth + 1][cursor[depth]->to]) ++cursor[depth];
      if (cursor[depth] == end) { --depth; continue; }
      current[depth + 1] = cursor[depth]->to;
      ++cursor[depth];
      ++depth;
      if (depth < frames - 1) cursor[depth] = complex.outBegin(depth, current[depth]);
    }
  }
  return paths;
}

struct Interval {
  int lower = 0;              // path id of the lower bound
  int upper = 0;              // path id of the upper bound
  std::vector<int> span;      // [F] key edges from lower to upper bound on each frame
  std::vector<int> members;   // candidate path ids strictly between the bounds
};

}  // namespace

UntangleResult untanglePaper(const TutraceComplex& complex, const UntangleParams& params, const Progress& progress) {
  const int frames = complex.frameCount();
  if (frames == 0) throw Error(ErrorKind::BadInput, "untangling: the shot has no frame");
  UntangleResult result;
  result.path_cap = params.path_cap > 0 ? params.path_cap : pathCapForBudget(frames, params.memory_budget_bytes);
  result.path_count = countPaths(complex, result.path_cap + 1);
  if (result.path_count > result.path_cap)
    throw Error(ErrorKind::PipelineLimit,
                "untangling (paper method): more than " + std::to_string(result.path_cap) +
                    " animated vertices to generate over " + std::to_string(frames) +
                    " frames (the paper's path enumeration grows exponentially with the frame count); "
                    "shorten the shot with --frames or raise --untangle-cap");
  if (result.path_count == 0)
    throw Error(ErrorKind::BadInput, "untangling: no path of temporal edges spans the shot "
                                     "(some frame pair has no usable match)");

  const std::vector<int> paths = enumeratePaths(complex, result.path_count, progress);
  const int count = static_cast<int>(paths.size() / frames);
  auto key = [&](int path, int f) { return paths[static_cast<std::size_t>(path) * frames + f]; };

  // av_ref: most one-to-one edges.
  std::vector<std::vector<int>> in_degree(frames > 1 ? frames - 1 : 0);
  for (int f = 0; f + 1 < frames; ++f) in_degree[f] = complex.inDegrees(f);
  int reference = 0, best_score = -1;
  for (int p = 0; p < count; ++p) {
    int score = 0;
    for (int f = 0; f + 1 < frames; ++f)
      score += complex.outDegree(f, key(p, f)) == 1 && in_degree[f][key(p, f + 1)] == 1;
    if (score > best_score) { best_score = score; reference = p; }
  }

  // prefix[f][k]: arc length from key vertex 0 along 0..k-1 over a doubled cycle.
  std::vector<std::vector<double>> prefix(frames);
  for (int f = 0; f < frames; ++f) {
    const Polygon& cycle = complex.key_cycles[f];
    const int n = static_cast<int>(cycle.size());
    prefix[f].assign(2 * n + 1, 0.0);
    for (int k = 0; k < 2 * n; ++k) prefix[f][k + 1] = prefix[f][k] + distance(cycle[k % n], cycle[(k + 1) % n]);
  }
  auto offset = [&](int f, int from, int to) {
    const int n = complex.cycleSize(f);
    return ((to - from) % n + n) % n;
  };
  auto arc = [&](int f, int from, int steps) { return prefix[f][from + steps] - prefix[f][from]; };

  std::vector<int> next(count, -1);
  next[reference] = reference;
  std::deque<Interval> queue;
  {
    Interval whole;
    whole.lower = whole.upper = reference;
    whole.span.resize(frames);
    for (int f = 0; f < frames; ++f) whole.span[f] = complex.cycleSize(f);
    for (int p = 0; p < count; ++p)
      if (p != reference) whole.members.push_back(p);
    queue.push_back(std::move(whole));
  }
  std::int64_t processed = 0;
  while (!queue.empty()) {
    Interval interval = std::move(queue.front());
    queue.pop_front();
    if (interval.members.empty()) continue;
    if (progress.cancelled()) throw Cancelled{};
    int mid = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int c : interval.members) {
      double worst = 0.0;
      for (int f = 0; f < frames && worst < best; ++f) {
        const int lo = key(interval.lower, f), at = key(c, f);
        const int steps = offset(f, lo, at);
        worst = std::max({worst, arc(f, lo, steps), arc(f, at, interval.span[f] - steps)});
      }
      if (worst < best) { best = worst; mid = c; }
    }
    next[mid] = next[interval.lower];
    next[interval.lower] = mid;
    Interval left, right;
    left.lower = interval.lower; left.upper = mid;
    right.lower = mid; right.upper = interval.upper;
    left.span.resize(frames);
    right.span.resize(frames);
    for (int f = 0; f < frames; ++f) {
      left.span[f] = offset(f, key(interval.lower, f), key(mid, f));
      right.span[f] = interval.span[f] - left.span[f];
    }
    for (int c : interval.members) {
      if (c == mid) continue;
      bool in_left = true, in_right = true;
      for (int f = 0; f < frames && (in_left || in_right); ++f) {
        in_left = in_left && offset(f, key(left.lower, f), key(c, f)) <= left.span[f];
        in_right = in_right && offset(f, key(right.lower, f), key(c, f)) <= right.span[f];
      }
      if (in_left) left.members.push_back(c);
      else if (in_right) right.members.push_back(c);
    }
    processed += static_cast<std::int64_t>(interval.members.size());
    progress.report(std::min(1.0, static_cast<double>(processed) / (static_cast<double>(count) * 20.0)));
    interval = Interval{};
    queue.push_back(std::move(left));
    queue.push_back(std::move(right));
  }

  result.cycle.frame_count = frames;
  int p = reference;
  do {
    for (int f = 0; f < frames; ++f) result.cycle.key_index.push_back(key(p, f));
    p = next[p];
  } while (p != reference);
  return result;
}

UntangleResult untangle(const TutraceComplex& complex, const UntangleParams& params, const Progress& progress) {
  UntangleResult result = params.method == UntangleMethod::Paper ? untanglePaper(complex, params, progress)
                                                                  : untangleSequential(complex, params, progress);
  result.repaired = repairCrossings(result.cycle, complex, &result.repaired_vertices);
  return result;
}

const char* untangleMethodName(UntangleMethod method) {
  return method == UntangleMethod::Paper ? "paper" : "sequential";
}

}  // namespace tutrace
