// What the complex debugger marks, as data: where untangling split, retired and
// repaired animated vertices on a frame, where a frame pair has events, and where a
// polygon crosses itself. The viewport draws them with the glyphs of viewport_draw.h.
#pragma once

#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {
struct AnimatedCycle;
struct PipelineResult;
}  // namespace tutrace

namespace tutrace::app {

enum class MarkKind { Split, Retired, Repaired };

struct ComplexMark {
  MarkKind kind = MarkKind::Split;
  Vec2 at;         // image px, on the frame's key cycle
  int vertex = 0;  // animated vertex (Retired: index among the retired ones)
};

// The marks on frame `f` (from the shape's first frame): a split where a vertex leaves
// the key vertex it shared with its predecessor on f - 1, every retired vertex where
// it would stand, every vertex inserted against a crossing.
std::vector<ComplexMark> complexMarks(const PipelineResult& result, int f);

// [F-1] per frame pair g -> g+1: the vertices that split there.
std::vector<int> splitCounts(const AnimatedCycle& cycle);

// Where the closed polygon crosses itself (proper crossings of non-adjacent edges).
std::vector<Vec2> crossingPoints(const Polygon& polygon);

}  // namespace tutrace::app
