// Private to sequential untangling: its last pass, which retires the animated vertices
// that carry no shape and so bounds N, the animated cycle's size.
#pragma once

#include "tutrace/complex.h"

namespace tutrace::detail {

// Retires, cheapest first, animated vertices of `cycle` that stay within `tolerance` of
// their neighbours' chord on every frame, while more than 3 remain (none for a negative
// tolerance); returns how many. A retired vertex's neighbours are measured again.
// `retired`, when given, gets the retired vertices' key vertices (frame_count as cycle's).
int retireRedundant(AnimatedCycle& cycle, const TutraceComplex& complex, double tolerance,
                    AnimatedCycle* retired = nullptr);

}  // namespace tutrace::detail
