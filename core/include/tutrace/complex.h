// The Tutrace complex (paper section 3.3) as plain indexed data: key vertices grouped
// in one key cycle per frame (key edges join consecutive vertices of a cycle), and
// temporal edges between key vertices of consecutive frames. An animated vertex is a
// path of temporal edges, stored as one key-vertex index per frame.
#pragma once

#include <vector>

#include "tutrace/geometry.h"
#include "tutrace/matching.h"

namespace tutrace {

struct TemporalEdge {
  int from = 0;  // index in key cycle f
  int to = 0;    // index in key cycle f + 1
};

struct TutraceComplex {
  std::vector<Polygon> key_cycles;                  // [F] key vertices of frame f, circular order
  std::vector<std::vector<TemporalEdge>> temporal;  // [F-1] edges f -> f+1, sorted by (from, to), unique
  std::vector<std::vector<int>> out_offset;         // [F-1][n_f + 1] CSR into temporal[f] by `from`
  std::vector<RigidTransform> motion;               // [F-1] ICP motion of frame f onto f+1

  int frameCount() const { return static_cast<int>(key_cycles.size()); }
  int cycleSize(int f) const { return static_cast<int>(key_cycles[f].size()); }
  // Successors of key vertex i of frame f in frame f+1 (a range in temporal[f]).
  const TemporalEdge* outBegin(int f, int i) const { return temporal[f].data() + out_offset[f][i]; }
  const TemporalEdge* outEnd(int f, int i) const { return temporal[f].data() + out_offset[f][i + 1]; }
  int outDegree(int f, int i) const { return out_offset[f][i + 1] - out_offset[f][i]; }
  std::vector<int> inDegrees(int f) const;  // [n_{f+1}] number of edges into each vertex of f+1
};

// Both match directions become temporal edges: (f,i)->(f+1,j) when forward[i] == j
// or backward[j] == i, so reading the shot backwards gives the same complex.
TutraceComplex buildComplex(std::vector<Polygon> key_cycles, const std::vector<FrameMatch>& matches);

// An animated cycle: N animated vertices in circular order, each a key vertex per frame.
struct AnimatedCycle {
  int frame_count = 0;
  std::vector<int> key_index;  // [vertex_count * frame_count]: key_index[v * F + f]
  int vertexCount() const { return frame_count == 0 ? 0 : static_cast<int>(key_index.size()) / frame_count; }
  int at(int v, int f) const { return key_index[static_cast<std::size_t>(v) * frame_count + f]; }
};

// Positions of N vertices over F frames, dense in time (before temporal pruning).
struct AnimatedPolygon {
  int vertex_count = 0;
  int frame_count = 0;
  std::vector<Vec2> points;  // [frame_count * vertex_count]: points[f * N + v]
  Vec2 at(int v, int f) const { return points[static_cast<std::size_t>(f) * vertex_count + v]; }
  Vec2& at(int v, int f) { return points[static_cast<std::size_t>(f) * vertex_count + v]; }
  Polygon frame(int f) const {
    auto begin = points.begin() + static_cast<std::ptrdiff_t>(f) * vertex_count;
    return Polygon(begin, begin + vertex_count);
  }
};

AnimatedPolygon cyclePositions(const AnimatedCycle& cycle, const TutraceComplex& complex);

}  // namespace tutrace
