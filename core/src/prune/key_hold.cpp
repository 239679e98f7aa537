#include "prune/key_hold.h"

#include <algorithm>

namespace tutrace::detail {

KeyHold keyHold(const TemporalPruneParams& params, int frames) {
  KeyHold hold;
  hold.is_key.assign(static_cast<std::size_t>(std::max(frames, 0)), 0);
  hold.open.assign(hold.is_key.size(), 1);
  if (frames <= 0) return hold;
  hold.is_key[0] = hold.is_key[frames - 1] = 1;
  for (int f : params.forced_keyframes)
    if (f >= 0 && f < frames) hold.is_key[f] = 1;
  if (params.held_keyframes.empty()) return hold;
  std::fill(hold.open.begin(), hold.open.end(), 0);
  for (int f : params.held_keyframes)
    if (f >= 0 && f < frames) hold.is_key[f] = 1;
  // Spans merged where they overlap: the ends of the merged ones stay keys, the frames
  // between them are open (the held keys there go, the forced ones stay).
  std::vector<FrameSpan> spans;
  for (FrameSpan s : params.open_spans) {
    s.first = std::clamp(s.first, 0, frames - 1);
    s.last = std::clamp(s.last, 0, frames - 1);
    if (s.last - s.first >= 2) spans.push_back(s);
  }
  std::sort(spans.begin(), spans.end(), [](FrameSpan a, FrameSpan b) { return a.first < b.first; });
  std::vector<FrameSpan> merged;
  for (const FrameSpan& s : spans) {
    if (!merged.empty() && s.first < merged.back().last) merged.back().last = std::max(merged.back().last, s.last);
    else merged.push_back(s);
  }
  for (const FrameSpan& s : merged) {
    hold.is_key[s.first] = hold.is_key[s.last] = 1;
    for (int f = s.first + 1; f < s.last; ++f) {
      hold.open[f] = 1;
      hold.is_key[f] = 0;
    }
  }
  for (int f : params.forced_keyframes)
    if (f >= 0 && f < frames) hold.is_key[f] = 1;
  return hold;
}

}  // namespace tutrace::detail
