// Stage 4a, spatial pruning (paper section 7.1): remove animated vertices where the
// shape stays flat over the whole shot, by an exact minimum-weight circuit over
// shortcuts of at most l_max original edges (Potrace's optimal polygon, in time).
#pragma once

#include <vector>

#include "tutrace/complex.h"
#include "tutrace/progress.h"

namespace tutrace {

struct SpatialPruneParams {
  int l_max = 5;        // most original edges one shortcut may replace
  double w_base = 0.5;  // weight of every kept edge; a shortcut adds its max error (px) over all frames
  std::vector<int> forced;  // input vertices that must be kept (e.g. pinned by the user), any order
  bool operator==(const SpatialPruneParams&) const = default;
};

struct SpatialPruneResult {
  std::vector<int> kept;    // indices of the input's animated vertices, in circular order
  AnimatedPolygon polygon;  // the kept vertices over every frame
  double total_weight = 0.0;
  int forbidden_for_crossing = 0;  // shortcuts refused because the result crossed itself
};

// Weight of the shortcut from vertex u over `steps` original edges: w_base plus the
// largest distance, over all frames, of a skipped vertex to the shortcut segment.
double shortcutWeight(const AnimatedPolygon& polygon, int u, int steps, double w_base);

// Exact minimum-weight circuit. Every circuit visits one of any l_max consecutive
// vertices, so one shortest-path pass from each start in such a window is exact:
// O(l_max^2 N) passes' work after O(l_max^2 N F) weights. A shortcut crossing an
// edge of the input on any frame is not allowed; if the chosen circuit still crosses
// itself on some frame, the shortcuts involved are forbidden and the circuit is
// recomputed, so the result is simple on every frame whenever the input is.
SpatialPruneResult pruneSpatial(const AnimatedPolygon& polygon, const SpatialPruneParams& params,
                                const Progress& progress = {});

}  // namespace tutrace
