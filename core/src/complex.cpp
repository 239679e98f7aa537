#include "tutrace/complex.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace tutrace {

std::vector<int> TutraceComplex::inDegrees(int f) const {
  std::vector<int> degree(key_cycles[f + 1].size(), 0);
  for (const TemporalEdge& e : temporal[f]) ++degree[e.to];
  return degree;
}

TutraceComplex buildComplex(std::vector<Polygon> key_cycles, const std::vector<FrameMatch>& matches) {
  if (!key_cycles.empty() && matches.size() + 1 != key_cycles.size())
    throw std::logic_error("buildComplex: need one FrameMatch per consecutive frame pair");
  TutraceComplex complex;
  complex.key_cycles = std::move(key_cycles);
  const int frames = complex.frameCount();
  complex.temporal.resize(frames > 0 ? frames - 1 : 0);
  complex.out_offset.resize(complex.temporal.size());
  for (const FrameMatch& m : matches) complex.motion.push_back(m.transform);
  for (int f = 0; f + 1 < frames; ++f) {
    std::vector<TemporalEdge>& edges = complex.temporal[f];
    const FrameMatch& m = matches[f];
    for (int i = 0; i < static_cast<int>(m.forward.size()); ++i)
      if (m.forward[i] >= 0) edges.push_back({i, m.forward[i]});
    for (int j = 0; j < static_cast<int>(m.backward.size()); ++j)
      if (m.backward[j] >= 0) edges.push_back({m.backward[j], j});
    std::sort(edges.begin(), edges.end(),
              [](TemporalEdge a, TemporalEdge b) { return a.from != b.from ? a.from < b.from : a.to < b.to; });
    edges.erase(std::unique(edges.begin(), edges.end(),
                            [](TemporalEdge a, TemporalEdge b) { return a.from == b.from && a.to == b.to; }),
                edges.end());
    std::vector<int>& offset = complex.out_offset[f];
    offset.assign(complex.key_cycles[f].size() + 1, 0);
    for (const TemporalEdge& e : edges) ++offset[e.from + 1];
    for (std::size_t i = 1; i < offset.size(); ++i) offset[i] += offset[i - 1];
  }
  return complex;
}

AnimatedPolygon cyclePositions(const AnimatedCycle& cycle, const TutraceComplex& complex) {
  AnimatedPolygon result;
  result.vertex_count = cycle.vertexCount();
  result.frame_count = cycle.frame_count;
  result.points.resize(static_cast<std::size_t>(result.vertex_count) * result.frame_count);
  for (int f = 0; f < cycle.frame_count; ++f)
    for (int v = 0; v < result.vertex_count; ++v) result.at(v, f) = complex.key_cycles[f][cycle.at(v, f)];
  return result;
}

}  // namespace tutrace
