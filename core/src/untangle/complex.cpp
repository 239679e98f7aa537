#include "tutrace/complex.h"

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
  // Sorted by (from, to) and unique without a sort: backward matches, listed by
  // increasing `to`, are bucketed by `from` (a stable counting sort), and each bucket
  // takes its one forward match at its place unless a backward match already is it.
  std::vector<int> by_from;
  for (int f = 0; f + 1 < frames; ++f) {
    std::vector<TemporalEdge>& edges = complex.temporal[f];
    const FrameMatch& m = matches[f];
    const int count = static_cast<int>(complex.key_cycles[f].size());
    const int backward_count = static_cast<int>(m.backward.size());
    std::vector<int>& offset = complex.out_offset[f];
    offset.assign(count + 1, 0);  // first the backward buckets' starts, then the CSR
    for (int j = 0; j < backward_count; ++j)
      if (m.backward[j] >= 0) ++offset[m.backward[j] + 1];
    for (int i = 1; i <= count; ++i) offset[i] += offset[i - 1];
    by_from.resize(offset[count]);
    for (int j = 0; j < backward_count; ++j)
      if (m.backward[j] >= 0) by_from[offset[m.backward[j]]++] = j;  // offset[i]: end of bucket i now
    edges.reserve(m.forward.size() + by_from.size());
    int bucket_begin = 0;
    for (int i = 0; i < count; ++i) {
      const int bucket_end = offset[i];
      offset[i] = static_cast<int>(edges.size());
      const int forward = i < static_cast<int>(m.forward.size()) ? m.forward[i] : -1;
      int k = bucket_begin;
      for (; k < bucket_end && by_from[k] < forward; ++k) edges.push_back({i, by_from[k]});
      if (forward >= 0 && (k == bucket_end || by_from[k] != forward)) edges.push_back({i, forward});
      for (; k < bucket_end; ++k) edges.push_back({i, by_from[k]});
      bucket_begin = bucket_end;
    }
    offset[count] = static_cast<int>(edges.size());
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
