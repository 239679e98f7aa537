#include "prune/copied_keys.h"

#include <algorithm>
#include <limits>

#include "support/parallel.h"

namespace tutrace::detail {

std::vector<int> fewestCopiedKeys(const KeyFitProblem& problem, const AnimatedPolygon& own,
                                  const FrameDeviation& deviation, double theta, const std::vector<int>& forced) {
  const int frames = problem.frames(), n = problem.vertices();
  if (frames <= 2) {
    std::vector<int> keys{0};
    if (frames == 2) keys.push_back(1);
    return frames == 0 ? std::vector<int>{} : keys;
  }
  std::vector<char> is_forced(frames, 0);
  for (int f : forced)
    if (f >= 0 && f < frames) is_forced[f] = 1;
  // Every frame within theta between copies of frames a and b. The answer is the same
  // in any order, so `r_over`, where a shorter span from a failed, is tried first (a
  // longer one mostly fails there too); it is set to where this span fails.
  auto spanHolds = [&](int a, int b, int& r_over) {
    Polygon shape(n);
    auto within = [&](int f) {
      const double t = static_cast<double>(f - a) / (b - a);
      for (int i = 0; i < n; ++i) {
        shape[i] = lerp(own.at(i, a), own.at(i, b), t);
        if (!problem.frame_transform.empty()) shape[i] = problem.frame_transform[f].apply(shape[i], problem.center);
      }
      return !(deviation(f, shape) > theta);
    };
    if (r_over > a && r_over < b && !within(r_over)) return false;
    for (int f = a + 1; f < b; ++f)
      if (f != r_over && !within(f)) {
        r_over = f;
        return false;
      }
    return true;
  };
  // reach[a]: the frames b > a a span from a may end on (a + 1 always).
  std::vector<std::vector<int>> reach(frames);
  parallelFor(frames - 1, [&](int a) {
    int failures = 0, over = -1;
    for (int b = a + 1; b < frames && b - a <= kLongestSpan; ++b) {
      if (spanHolds(a, b, over)) {
        reach[a].push_back(b);
        failures = 0;
      } else if (++failures == kSpanFailures) {
        break;
      }
      if (is_forced[b]) break;  // no span passes over a forced key
    }
  });
  // Fewest keys to reach each frame; ties to the latest previous key (the earlier
  // frames' spans are searched first, so the lowest such one).
  constexpr int kUnreached = std::numeric_limits<int>::max();
  std::vector<int> count(frames, kUnreached), previous(frames, -1);
  count[0] = 1;
  for (int a = 0; a + 1 < frames; ++a) {
    if (count[a] == kUnreached) continue;
    for (int b : reach[a])
      if (count[a] + 1 < count[b] || (count[a] + 1 == count[b] && a > previous[b])) {
        count[b] = count[a] + 1;
        previous[b] = a;
      }
  }
  std::vector<int> keys;
  for (int f = frames - 1; f >= 0; f = previous[f]) keys.push_back(f);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

}  // namespace tutrace::detail
