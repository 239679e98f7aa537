// The invariants every decoded frame keeps, whatever its format, for the decoder fuzz
// targets; and the settings their first input byte picks.
#pragma once

#include <cstdint>

#include "fuzz_check.h"
#include "input/mask_decode.h"

namespace tutrace {

// Byte `b`: bits 0-1 the channel mode, bits 3-7 the threshold (/31). Small pixel
// limit: the fuzzer explores headers, not the allocator (the limit itself is tested).
inline detail::DecodeOptions fuzzOptions(std::uint8_t b) {
  detail::DecodeOptions options;
  options.mode = static_cast<ChannelMode>(b & 3);
  options.threshold = static_cast<double>(b >> 3) / 31.0;
  options.max_pixels = 1 << 16;
  return options;
}

inline void checkDecodedFrame(const detail::DecodedFrame& d, const detail::DecodeOptions& options) {
  FUZZ_CHECK(d.width > 0 && d.height > 0 && std::int64_t{d.width} * d.height <= options.max_pixels);
  FUZZ_CHECK(d.channels >= 1 && d.channels <= 4);
  FUZZ_CHECK(d.color.width() == d.width && d.color.height() == d.height);
  FUZZ_CHECK(d.alpha.empty() || (d.alpha.width() == d.width && d.alpha.height() == d.height));
  FUZZ_CHECK(d.has_alpha || !d.alpha_non_opaque);
}

}  // namespace tutrace
