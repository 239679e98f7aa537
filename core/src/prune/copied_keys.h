// Private to temporal pruning: the fewest keys copied from their frames. A key that
// holds its frame's own shape decouples the spans on its two sides, so whether a span
// between two such keys keeps every frame within the bound depends on that span alone,
// and the fewest keys are a shortest path over the frames. Fitted keys start from the
// better of this and their own greedy choice.
#pragma once

#include <vector>

#include "prune/key_fit.h"

namespace tutrace::detail {

// The key frames (sorted, first and last frame and every forced frame included) of the
// fewest keys copied from `own` [N x F] (shape coordinates) such that every frame
// between two keys strays at most theta by `deviation`. A span is extended frame by
// frame from its first key until it has failed kSpanFailures times in a row (a longer
// one that would hold again is not looked for) or reaches kLongestSpan frames.
std::vector<int> fewestCopiedKeys(const KeyFitProblem& problem, const AnimatedPolygon& own,
                                  const FrameDeviation& deviation, double theta, const std::vector<int>& forced);

constexpr int kSpanFailures = 3;
constexpr int kLongestSpan = 200;

}  // namespace tutrace::detail
