// libpotrace in polygon mode on Tutrace's BitMask.
#include "potrace_baseline.h"

#include <potracelib.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace tutrace::baselines {

namespace {

static_assert(sizeof(potrace_word) == sizeof(std::uint64_t), "potrace words are 64-bit here");

// BitMask keeps pixel x at bit x % 64 (LSB first); potrace wants the leftmost pixel in
// the most significant bit, so each word is bit-reversed.
std::uint64_t reverseBits(std::uint64_t v) {
  v = ((v >> 1) & 0x5555555555555555ULL) | ((v & 0x5555555555555555ULL) << 1);
  v = ((v >> 2) & 0x3333333333333333ULL) | ((v & 0x3333333333333333ULL) << 2);
  v = ((v >> 4) & 0x0F0F0F0F0F0F0F0FULL) | ((v & 0x0F0F0F0F0F0F0F0FULL) << 4);
  return __builtin_bswap64(v);
}

struct StateFree {
  void operator()(potrace_state_t* s) const { potrace_state_free(s); }
};
struct ParamFree {
  void operator()(potrace_param_t* p) const { potrace_param_free(p); }
};

}  // namespace

PathSet tracePotrace(const BitMask& mask, const PotraceOptions& options) {
  // Scanline y of the potrace bitmap is image row y, so potrace's coordinates are
  // Tutrace's (pixel (x, y) covers [x, x+1] x [y, y+1]); only the orientation flips,
  // which the even-odd fill ignores.
  std::vector<potrace_word> words(mask.words().size());
  for (std::size_t i = 0; i < words.size(); ++i) words[i] = reverseBits(mask.words()[i]);
  potrace_bitmap_t bitmap{mask.width(), mask.height(), mask.wordsPerRow(), words.data()};

  std::unique_ptr<potrace_param_t, ParamFree> param(potrace_param_default());
  if (!param) throw std::runtime_error("potrace_param_default failed");
  param->turdsize = options.turdsize;
  param->alphamax = 0.0;
  param->opticurve = 0;
  std::unique_ptr<potrace_state_t, StateFree> state(potrace_trace(param.get(), &bitmap));
  if (!state || state->status != POTRACE_STATUS_OK) throw std::runtime_error("potrace_trace failed");

  PathSet paths;
  for (const potrace_path_t* path = state->plist; path; path = path->next) {
    const potrace_curve_t& curve = path->curve;
    Polygon polygon;
    polygon.reserve(static_cast<std::size_t>(curve.n));
    for (int i = 0; i < curve.n; ++i) {
      if (curve.tag[i] != POTRACE_CORNER) throw std::runtime_error("potrace: curve segment in polygon mode");
      polygon.push_back({curve.c[i][1].x, curve.c[i][1].y});
    }
    paths.push_back(std::move(polygon));
  }
  return paths;
}

std::string potraceVersion() { return potrace_version(); }

std::string potraceOptionsText(const PotraceOptions& options) {
  return "alphamax 0, opticurve off (polygon mode, = `potrace -a 0 -n`), turdsize " +
         std::to_string(options.turdsize) + " (default), turnpolicy minority (default)";
}

}  // namespace tutrace::baselines
