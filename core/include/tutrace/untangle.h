// Stage 3, untangling (paper section 6): extract from the Tutrace complex one
// animated cycle whose vertices respect the circular order of every key cycle (no
// twists).
//
// Method "sequential" (default): walks the frames once, carrying the animated cycle
// from frame f to f+1 by an order-preserving circular correspondence with key cycle
// f+1 (a dynamic program once a cut point is fixed), so it is crossing-free by
// construction and linear in the frame count. An animated vertex splits where key
// cycle f+1 has detail the cycle cannot skip within `skip_tolerance`, several may
// share a key vertex where detail vanishes, and animated vertices that stay redundant
// over the whole shot are retired at the end.
//
// Method "paper": every path of temporal edges from the first to the last frame is
// an animated vertex (6.1); Algorithm 1's divide and conquer orders a subset of them
// (6.3). The number of paths grows exponentially with the frame count, so it is
// counted first (saturating dynamic program) and refused past `path_cap`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tutrace/complex.h"
#include "tutrace/progress.h"

namespace tutrace {

enum class UntangleMethod { Sequential, Paper };

struct UntangleParams {
  UntangleMethod method = UntangleMethod::Sequential;
  // Sequential method.
  // px^2: cost of adding an animated vertex (a split). Every split adds a vertex for the
  // whole shot, so it is priced far above any placement: splits happen where detail
  // cannot be covered by moving the existing vertices.
  double split_penalty = 10000.0;
  double tangential_weight = 0.25;  // weight of sliding along the contour vs moving off it in a placement's cost
  double normal_penalty = 400.0;  // px^2 added to a placement whose normals disagree (thin-gap guard)
  double spare_weight = 0.1;      // placement cost factor of an animated vertex sharing a key vertex with its predecessor
  double skip_tolerance = 1.0;    // px: a key vertex may be left out when this close to the chord
  int max_skip = 10;              // most key edges between consecutive animated vertices' key vertices
  double retire_tolerance = 0.25; // px: retire an animated vertex this close to its neighbours' chord on every frame
  // Paper method: most paths the paper method may enumerate; 0 = derive from memory_budget_bytes.
  std::int64_t path_cap = 0;
  std::int64_t memory_budget_bytes = 512LL << 20;
  bool operator==(const UntangleParams&) const = default;
};

struct UntangleResult {
  AnimatedCycle cycle;
  std::int64_t path_count = 0;   // animated vertices generated (paper) / before retiring (sequential)
  int splits = 0;                // sequential: animated vertices added by splits
  int retired = 0;               // sequential: animated vertices retired as redundant
  int repaired = 0;              // animated vertices inserted to undo a crossing (see repairCrossings)
  std::int64_t path_cap = 0;     // the cap in force
  int reference_vertex = 0;      // index in `cycle` of av_ref (always 0)
  // Where the cycle was changed, for the editor's debugger: the retired vertices' key
  // vertices on every frame (AnimatedCycle's layout), and the indices in `cycle` of the
  // vertices repairCrossings inserted, ascending.
  AnimatedCycle retired_cycle;
  std::vector<int> repaired_vertices;
};

// Saturating count of first-to-last-frame paths (stops growing past `saturate_at`).
std::int64_t countPaths(const TutraceComplex& complex, std::int64_t saturate_at);

// The cap derived from a memory budget: each path costs one int per frame plus bookkeeping.
std::int64_t pathCapForBudget(int frame_count, std::int64_t budget_bytes);

// Dispatches on params.method, then repairs crossings (repairCrossings).
UntangleResult untangle(const TutraceComplex& complex, const UntangleParams& params, const Progress& progress = {});

// Paper method. Throws Error(PipelineLimit) when the path count exceeds the cap, and
// Error(BadInput) when no path spans the shot (a frame pair with no temporal edge).
UntangleResult untanglePaper(const TutraceComplex& complex, const UntangleParams& params, const Progress& progress = {});

// Sequential method; time O(F * N * n * max_skip), memory O(F * N).
UntangleResult untangleSequential(const TutraceComplex& complex, const UntangleParams& params,
                                  const Progress& progress = {});

const char* untangleMethodName(UntangleMethod method);

// Keeping a subsequence of each key cycle keeps the circular order but can still
// cross itself where a long chord skips a concavity. Wherever frame f's polygon
// crosses, an animated vertex is inserted in the middle (by arc length, on every
// frame) of each crossing chord's key interval, until no frame crosses. Order is
// kept, so this never twists; it ends because chords only get shorter, and a chord
// of one key edge is an edge of the (simple) key cycle. Returns the number inserted;
// `inserted`, when given, gets their indices in the repaired cycle.
int repairCrossings(AnimatedCycle& cycle, const TutraceComplex& complex, std::vector<int>* inserted = nullptr);

}  // namespace tutrace
