#include "editor/complex_marks.h"

#include "tutrace/pipeline.h"

namespace tutrace::app {

namespace {

// Vertex v + 1 splits from v between frames g and g + 1.
bool splitsAfter(const AnimatedCycle& cycle, int v, int g) {
  const int next = (v + 1) % cycle.vertexCount();
  return cycle.at(v, g) == cycle.at(next, g) && cycle.at(v, g + 1) != cycle.at(next, g + 1);
}

}  // namespace

std::vector<ComplexMark> complexMarks(const PipelineResult& result, int f) {
  std::vector<ComplexMark> marks;
  if (!result.complex || !result.untangled || f < 0 || f >= result.complex->frameCount()) return marks;
  const Polygon& keys = result.complex->key_cycles[static_cast<std::size_t>(f)];
  const UntangleResult& u = *result.untangled;
  const AnimatedCycle& cycle = u.cycle;
  const int n = cycle.vertexCount();
  if (f > 0 && n > 1)
    for (int v = 0; v < n; ++v)
      if (splitsAfter(cycle, v, f - 1)) marks.push_back({MarkKind::Split, keys[cycle.at((v + 1) % n, f)], (v + 1) % n});
  if (u.retired_cycle.frame_count == cycle.frame_count)
    for (int r = 0; r < u.retired_cycle.vertexCount(); ++r)
      marks.push_back({MarkKind::Retired, keys[u.retired_cycle.at(r, f)], r});
  for (int v : u.repaired_vertices)
    if (v < n) marks.push_back({MarkKind::Repaired, keys[cycle.at(v, f)], v});
  return marks;
}

std::vector<int> splitCounts(const AnimatedCycle& cycle) {
  const int frames = cycle.frame_count, n = cycle.vertexCount();
  std::vector<int> counts(frames > 1 ? static_cast<std::size_t>(frames - 1) : 0, 0);
  if (n < 2) return counts;
  for (int g = 0; g + 1 < frames; ++g)
    for (int v = 0; v < n; ++v) counts[static_cast<std::size_t>(g)] += splitsAfter(cycle, v, g);
  return counts;
}

std::vector<Vec2> crossingPoints(const Polygon& polygon) {
  std::vector<Vec2> points;
  const std::size_t n = polygon.size();
  for (const Crossing& c : findProperCrossings(polygon)) {
    const Vec2 a = polygon[static_cast<std::size_t>(c.edge_a)], b = polygon[(static_cast<std::size_t>(c.edge_a) + 1) % n];
    const Vec2 p = polygon[static_cast<std::size_t>(c.edge_b)], q = polygon[(static_cast<std::size_t>(c.edge_b) + 1) % n];
    const double denominator = cross(b - a, q - p);
    if (denominator == 0.0) continue;  // a proper crossing is never parallel; kept safe against rounding
    points.push_back(lerp(a, b, cross(p - a, q - p) / denominator));
  }
  return points;
}

}  // namespace tutrace::app
