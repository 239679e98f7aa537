// Mask loader: file bytes -> decoded image -> 1-bit masks -> cleaning, in every
// channel mode. The only acceptable failure is Error(BadInput) naming the file.
// Input: byte 0 chooses the channel mode and threshold, the rest is the file.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.h"
#include "input/mask_decode.h"
#include "tutrace/error.h"
#include "tutrace/mask_cleaning.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  if (size < 1) return 0;
  const ChannelMode mode = static_cast<ChannelMode>(data[0] & 3);
  const double threshold = static_cast<double>(data[0] >> 2) / 63.0;
  // Small limit: the fuzzer explores headers, not the allocator (the limit itself is tested).
  constexpr std::int64_t kMaxPixels = 1 << 16;
  const std::string path = "fuzz.png";
  try {
    detail::DecodedFrame d = detail::decodeFrameFromMemory(std::vector<unsigned char>(data + 1, data + size), path, 7,
                                                           mode, threshold, kMaxPixels);
    FUZZ_CHECK(d.width > 0 && d.height > 0 && std::int64_t{d.width} * d.height <= kMaxPixels);
    FUZZ_CHECK(d.channels >= 1 && d.channels <= 4 && (d.bits == 8 || d.bits == 16));
    FUZZ_CHECK(d.color.width() == d.width && d.color.height() == d.height);
    FUZZ_CHECK(d.alpha.empty() || (d.alpha.width() == d.width && d.alpha.height() == d.height));
    FUZZ_CHECK(d.has_alpha || !d.alpha_non_opaque);
    // Validation downstream of the decoder: cleaning keeps one component inside the
    // hole-filled raw mask.
    const CleanResult clean = cleanMask(d.color, nullptr);
    const BitMask filled = fillHoles(d.color);
    FUZZ_CHECK(clean.cleaned.width() == d.width && clean.cleaned.height() == d.height);
    FUZZ_CHECK((clean.component_count == 0) == (d.color.countSet() == 0));
    FUZZ_CHECK(clean.cleaned.countSet() <= filled.countSet());
    FUZZ_CHECK(labelComponents8(clean.cleaned).count() == (clean.component_count > 0 ? 1 : 0));
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadInput && e.path() == path && e.frame() == 7);
  }
  return 0;
}
