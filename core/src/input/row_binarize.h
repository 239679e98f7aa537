// Private to tutrace_core: binarizing decoded rows into the masks of a DecodedFrame,
// shared by every decoder. Integer channels test `value >= threshold x full scale`
// exactly on integers; float channels (OpenEXR, float TIFF) test `value >= threshold`
// on a 0..1 scale, the same meaning (a NaN never passes).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "input/mask_decode.h"
#include "support/simd.h"

namespace tutrace::detail {

// Smallest integer value that passes `value >= threshold * scale`.
inline std::int64_t cutoff(double threshold, double scale) {
  return static_cast<std::int64_t>(std::ceil(threshold * scale - 1e-9));
}

// What a channel value is compared as: int for integer samples, float for float ones.
template <typename T>
using SampleValue = std::conditional_t<std::is_floating_point_v<T>, float, int>;

// The per-pixel tests, on channel values.
template <typename V>
struct Thresholds {
  V cut;       // channel value >= cut passes
  V luma_cut;  // Rec.709 weights x 10000: integer luma test (65535 x 10000 fits in an int)
};

// Binarizes rows of N channels of type T. Mode and channel count are fixed per
// instance so the inner loop is branch-light; each 64-pixel word is built in a register
// and stored once. Trivially destructible: a JPEG error may longjmp over it.
template <typename T, int N>
class RowBinarizer {
 public:
  using V = SampleValue<T>;
  static constexpr bool kAlpha = N == 2 || N == 4;

  RowBinarizer(DecodedFrame& out, ChannelMode mode, Thresholds<V> t, V full)
      : out_(&out), mode_(mode), t_(t), full_(full), min_alpha_(full) {
    const int w = out.width, h = out.height;
    want_alpha_mask_ = kAlpha && (mode == ChannelMode::Alpha || mode == ChannelMode::Auto);
    want_color_mask_ = mode != ChannelMode::Alpha;
    out.color = BitMask(w, h);
    if (want_alpha_mask_ && mode == ChannelMode::Auto) out.alpha = BitMask(w, h);
    alpha_target_ = mode == ChannelMode::Auto ? &out.alpha : &out.color;
    // Alpha mode on a file without alpha: the whole image is opaque, so all foreground.
    all_set_ = mode == ChannelMode::Alpha && !kAlpha;
    if (all_set_)
      for (int y = 0; y < h; ++y) out.color.setSpan(y, 0, w);
  }

  void row(int y, const T* p) {
    if (all_set_) return;
    const int w = out_->width;
    const bool luma = mode_ == ChannelMode::Luma;
    std::uint64_t* color_row = out_->color.row(y);
    std::uint64_t* alpha_row = want_alpha_mask_ ? alpha_target_->row(y) : nullptr;
    for (int x0 = 0; x0 < w; x0 += 64) {
      const int count = std::min(64, w - x0);
      std::uint64_t color_bits = 0, alpha_bits = 0;
      int i = 0;
#if TUTRACE_SSE2
      // 8-bit grey, the usual mask file: 16 pixels per compare (SSE2 is baseline on x86-64).
      if constexpr (N == 1 && sizeof(T) == 1) {
        if (t_.cut >= 1 && t_.cut <= 255) {
          const __m128i cut = _mm_set1_epi8(static_cast<char>(t_.cut));
          for (; i + 16 <= count; i += 16, p += 16) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
            const __m128i passes = _mm_cmpeq_epi8(_mm_max_epu8(v, cut), v);  // unsigned v >= cut
            color_bits |= std::uint64_t{static_cast<std::uint16_t>(_mm_movemask_epi8(passes))} << i;
          }
        }
      }
#endif
      for (; i < count; ++i, p += N) {
        const V r = p[0], g = N >= 3 ? p[1] : p[0], b = N >= 3 ? p[2] : p[0];
        if constexpr (kAlpha) {
          const V a = p[N - 1];
          min_alpha_ = std::min(min_alpha_, a);
          alpha_bits |= std::uint64_t{a >= t_.cut} << i;
        }
        if (!want_color_mask_) continue;  // alpha mode: only the alpha test counts
        const bool fg = luma ? 2126 * r + 7152 * g + 722 * b >= t_.luma_cut : std::max({r, g, b}) >= t_.cut;
        color_bits |= std::uint64_t{fg} << i;
      }
      if (want_color_mask_) color_row[x0 >> 6] = color_bits;
      if (want_alpha_mask_) alpha_row[x0 >> 6] = alpha_bits;
    }
  }

  void finish() { out_->alpha_non_opaque = kAlpha && min_alpha_ < full_; }

 private:
  DecodedFrame* out_;
  ChannelMode mode_;
  Thresholds<V> t_;
  V full_;
  V min_alpha_;
  bool want_alpha_mask_ = false;
  bool want_color_mask_ = false;
  bool all_set_ = false;
  BitMask* alpha_target_ = nullptr;
};

template <typename T, int N, typename NextRow>
void binarizeRowsAs(DecodedFrame& out, ChannelMode mode, Thresholds<SampleValue<T>> t, SampleValue<T> full,
                    NextRow& next_row) {
  RowBinarizer<T, N> binarizer(out, mode, t, full);
  for (int y = 0; y < out.height; ++y) binarizer.row(y, next_row(y));
  binarizer.finish();
}

// Binarizes out.height rows of out.channels channels; next_row(y) gives row y, values
// in [0, full] (full: the file's full scale, 255, 65535 or a PNM maxval; ignored for
// float samples, whose full scale is 1).
template <typename T, typename NextRow>
void binarizeRows(DecodedFrame& out, ChannelMode mode, double threshold, int full, NextRow&& next_row) {
  using V = SampleValue<T>;
  Thresholds<V> t{};
  V top{};
  if constexpr (std::is_floating_point_v<T>) {
    t = {static_cast<float>(threshold), static_cast<float>(threshold * 10000.0)};
    top = 1.0f;
  } else {
    // Thresholds outside [0, 1] clamp to "everything" / "nothing" without overflowing.
    const auto clampCut = [](std::int64_t c, std::int64_t top) { return static_cast<int>(std::clamp<std::int64_t>(c, 0, top + 1)); };
    t = {clampCut(cutoff(threshold, full), full), clampCut(cutoff(threshold, full * 10000.0), std::int64_t{full} * 10000)};
    top = full;
  }
  switch (out.channels) {
    case 1: binarizeRowsAs<T, 1>(out, mode, t, top, next_row); break;
    case 2: binarizeRowsAs<T, 2>(out, mode, t, top, next_row); break;
    case 3: binarizeRowsAs<T, 3>(out, mode, t, top, next_row); break;
    default: binarizeRowsAs<T, 4>(out, mode, t, top, next_row); break;
  }
}

}  // namespace tutrace::detail
