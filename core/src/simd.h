// Private: whether the core's machine-specific fast paths (SSE2, little-endian word
// reads) are compiled. Every one has a portable twin with the same results;
// TUTRACE_NO_SIMD (CMake option of the same name) builds the twins on x86-64 too, so
// CI can test them (they are what other architectures run).
#pragma once

#if defined(__SSE2__) && !defined(TUTRACE_NO_SIMD)
#define TUTRACE_SSE2 1
#include <emmintrin.h>
#else
#define TUTRACE_SSE2 0
#endif

namespace tutrace::detail {
#if defined(TUTRACE_NO_SIMD)
inline constexpr bool kMachineFastPaths = false;
#else
inline constexpr bool kMachineFastPaths = true;
#endif
}  // namespace tutrace::detail
