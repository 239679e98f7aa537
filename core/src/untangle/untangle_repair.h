// Private: the crossing search of repairCrossings (untangle_repair.cpp), declared
// here for its white-box test.
#pragma once

#include <vector>

#include "tutrace/geometry.h"

namespace tutrace::detail {

// Sets split[e] for every chord e of `shape` (step[e] >= 2: the edge skips key
// vertices; `chords` lists them) and every other chord that findProperCrossings(shape)
// pairs with some edge, the same as marking its pairs' edges with step >= 2. `side`
// is scratch space.
void markCrossedChords(const Polygon& shape, const std::vector<int>& step, const std::vector<int>& chords,
                       std::vector<double>& side, std::vector<char>& split);

}  // namespace tutrace::detail
