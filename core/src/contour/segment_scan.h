// Private to the decimation: the fidelity scans of paper section 4.2's err_max
// constraint, i.e. how far consecutive traced boundary points lie from a candidate
// edge, two points at a time with SSE2 and the same bits as the scalar form.
#pragma once

#include <algorithm>

#include "support/simd.h"
#include "tutrace/geometry.h"

namespace tutrace::detail {

// Squared distance from p to [a, b]; squared so the hot loop avoids hypot. Not
// geometry.h's pointSegmentDistanceSquared: that rounds p - (a + t ab), this (p - a) - t ab.
inline double squaredSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double len2 = squaredNorm(ab);
  const double t = len2 > 0.0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return squaredNorm(ap - t * ab);
}


// The fidelity scans: squared distances of consecutive boundary points to one segment
// [a, a + ab] (len2 = |ab|^2 > 0), taken in order while they stay <= err2, each point's
// running maximum written out. Two points at a time with SSE2: the same operations per
// lane as squaredSegmentDistance (max/min clamp t like std::clamp, except t = -0 becomes
// +0, which squares to the same distance), so the same bits. The maxima are of
// non-negative numbers and so do not depend on the order; maxpd(d, run) keeps run for
// a NaN d, as std::max(run, d) does.
struct SegmentScan {
  Vec2 a, ab;
  double len2, err2;

  double distance2(Vec2 p) const {
    const Vec2 ap = p - a;
    const double t = std::clamp(dot(ap, ab) / len2, 0.0, 1.0);
    return squaredNorm(ap - t * ab);
  }

  // Forward over pts[0, count): the number k of leading points within err2; out[i] =
  // max(run, their distances up to i) for i < k, and run becomes the last of them.
  int leading(const Vec2* pts, int count, double& run, double* out) const {
    int i = 0;
#if TUTRACE_SSE2
    const Lanes s = lanes();
    __m128d m = _mm_set1_pd(run);
    for (; i + 2 <= count; i += 2) {
      const __m128d d2 = s.distance2(pts + i);  // lanes: points i, i + 1
      const int over = _mm_movemask_pd(_mm_cmpgt_pd(d2, s.err2));
      // lanes max(run, d_i), max(run, d_i, d_i+1)
      const __m128d first = _mm_max_pd(_mm_unpacklo_pd(d2, d2), m);
      const __m128d maxima = _mm_max_pd(_mm_unpackhi_pd(_mm_setzero_pd(), d2), first);
      if (over != 0) {
        if ((over & 1) == 0) {  // point i within, point i + 1 not
          _mm_store_sd(out + i, maxima);
          m = maxima;
          ++i;
        }
        run = _mm_cvtsd_f64(m);
        return i;
      }
      _mm_storeu_pd(out + i, maxima);
      m = _mm_unpackhi_pd(maxima, maxima);
    }
    run = _mm_cvtsd_f64(m);
#endif
    for (; i < count; ++i) {
      const double d2 = distance2(pts[i]);
      if (d2 > err2) break;
      run = std::max(run, d2);
      out[i] = run;
    }
    return i;
  }

  // Backward over pts[0, count), from the last: the number k of trailing points within
  // err2; out[i] = max(run, their distances from the last down to i) for i >= count - k.
  int trailing(const Vec2* pts, int count, double& run, double* out) const {
    int i = count;
#if TUTRACE_SSE2
    const Lanes s = lanes();
    __m128d m = _mm_set1_pd(run);
    for (; i >= 2; i -= 2) {
      const __m128d d2 = s.distance2(pts + i - 2);  // lanes: points i - 2, i - 1
      const int over = _mm_movemask_pd(_mm_cmpgt_pd(d2, s.err2));
      // lanes max(run, d_i-1, d_i-2), max(run, d_i-1)
      const __m128d last = _mm_max_pd(_mm_unpackhi_pd(d2, d2), m);
      const __m128d maxima = _mm_max_pd(_mm_unpacklo_pd(d2, _mm_setzero_pd()), last);
      if (over != 0) {
        if ((over & 2) == 0) {  // point i - 1 within, point i - 2 not
          _mm_storeh_pd(out + i - 1, maxima);
          m = _mm_unpackhi_pd(maxima, maxima);
          --i;
        }
        run = _mm_cvtsd_f64(m);
        return count - i;
      }
      _mm_storeu_pd(out + i - 2, maxima);
      m = _mm_unpacklo_pd(maxima, maxima);
    }
    run = _mm_cvtsd_f64(m);
#endif
    for (; i > 0; --i) {
      const double d2 = distance2(pts[i - 1]);
      if (d2 > err2) break;
      run = std::max(run, d2);
      out[i - 1] = run;
    }
    return count - i;
  }

 private:
#if TUTRACE_SSE2
  struct Lanes {
    __m128d ax, ay, abx, aby, len2, err2, zero, one;
    // Squared distances of pts[0] and pts[1], in that order.
    __m128d distance2(const Vec2* pts) const {
      const __m128d p0 = _mm_loadu_pd(&pts[0].x), p1 = _mm_loadu_pd(&pts[1].x);
      const __m128d apx = _mm_sub_pd(_mm_unpacklo_pd(p0, p1), ax), apy = _mm_sub_pd(_mm_unpackhi_pd(p0, p1), ay);
      __m128d t = _mm_div_pd(_mm_add_pd(_mm_mul_pd(apx, abx), _mm_mul_pd(apy, aby)), len2);
      t = _mm_min_pd(_mm_max_pd(t, zero), one);
      const __m128d dx = _mm_sub_pd(apx, _mm_mul_pd(t, abx)), dy = _mm_sub_pd(apy, _mm_mul_pd(t, aby));
      return _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
    }
  };
  Lanes lanes() const {
    return {_mm_set1_pd(a.x),   _mm_set1_pd(a.y),   _mm_set1_pd(ab.x),  _mm_set1_pd(ab.y),
            _mm_set1_pd(len2), _mm_set1_pd(err2), _mm_setzero_pd(), _mm_set1_pd(1.0)};
  }
#endif
};

}  // namespace tutrace::detail
