// Stage 3, untangling (paper section 6): extract from the Tutrace complex one
// animated cycle whose vertices respect the circular order of every key cycle (no
// twists).
//
// Method "paper": every path of temporal edges from the first to the last frame is
// an animated vertex (6.1); Algorithm 1's divide and conquer orders a subset of them
// (6.3). The number of paths grows exponentially with the frame count, so it is
// counted first (saturating dynamic program) and refused past `path_cap`.
#pragma once

#include <cstdint>
#include <string>

#include "tutrace/complex.h"
#include "tutrace/progress.h"

namespace tutrace {

enum class UntangleMethod { Paper };

struct UntangleParams {
  UntangleMethod method = UntangleMethod::Paper;
  // Most paths the paper method may enumerate; 0 = derive from memory_budget_bytes.
  std::int64_t path_cap = 0;
  std::int64_t memory_budget_bytes = 512LL << 20;
};

struct UntangleResult {
  AnimatedCycle cycle;
  std::int64_t path_count = 0;   // animated vertices generated
  std::int64_t path_cap = 0;     // the cap in force
  int reference_vertex = 0;      // index in `cycle` of av_ref (always 0)
};

// Saturating count of first-to-last-frame paths (stops growing past `saturate_at`).
std::int64_t countPaths(const TutraceComplex& complex, std::int64_t saturate_at);

// The cap derived from a memory budget: each path costs one int per frame plus bookkeeping.
std::int64_t pathCapForBudget(int frame_count, std::int64_t budget_bytes);

// Throws Error(PipelineLimit) when the path count exceeds the cap, and
// Error(BadInput) when no path spans the shot (a frame pair with no temporal edge).
UntangleResult untangle(const TutraceComplex& complex, const UntangleParams& params, const Progress& progress = {});

}  // namespace tutrace
