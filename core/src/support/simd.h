// Private: whether the core's machine-specific fast paths (SSE2, little-endian word
// reads) are compiled. Every one has a portable twin with the same results;
// TUTRACE_NO_SIMD (CMake option of the same name) builds the twins on x86-64 too, so
// CI can test them (they are what other architectures run).
#pragma once

#include <cmath>

#if defined(__SSE2__) && !defined(TUTRACE_NO_SIMD)
#define TUTRACE_SSE2 1
#include <emmintrin.h>
#else
#define TUTRACE_SSE2 0
#endif

namespace tutrace::detail {

// std::sqrt without the errno branch GCC adds to each call unless -fno-math-errno (a
// compare and a jump in the hot loops): sqrtsd itself, the same correctly rounded
// result. Only a negative argument differs, in the sign of its NaN, which is never read.
inline double sqrtNoErrno(double x) {
#if TUTRACE_SSE2
  const __m128d v = _mm_set_sd(x);
  return _mm_cvtsd_f64(_mm_sqrt_sd(v, v));
#else
  return std::sqrt(x);
#endif
}

#if defined(TUTRACE_NO_SIMD)
inline constexpr bool kMachineFastPaths = false;
#else
inline constexpr bool kMachineFastPaths = true;
#endif
}  // namespace tutrace::detail
