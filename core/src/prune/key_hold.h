// Private to temporal pruning: which frames a local re-keying may change
// (TemporalPruneParams::held_keyframes and open_spans).
#pragma once

#include <vector>

#include "tutrace/prune_temporal.h"

namespace tutrace::detail {

struct KeyHold {
  std::vector<char> is_key;  // [F] the keys to start from: first, last, forced and the held ones
  std::vector<char> open;    // [F] frames whose key status the pruning may change (all when nothing is held)
};

KeyHold keyHold(const TemporalPruneParams& params, int frames);

}  // namespace tutrace::detail
