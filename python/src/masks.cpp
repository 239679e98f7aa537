#include "masks.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

namespace tutrace::python {
namespace {

// Bit k set when byte k of the eight at `bytes` is nonzero, eight bytes at a time:
// the high bit of each byte flags a nonzero byte, and one multiply gathers the flags.
std::uint8_t insideBits(const std::uint8_t* bytes) {
  std::uint64_t v;
  std::memcpy(&v, bytes, sizeof v);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
  constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL, kHigh = 0x8080808080808080ULL;
  const std::uint64_t flags = (((v & kLow7) + kLow7) | v) & kHigh;
  return static_cast<std::uint8_t>(((flags >> 7) * 0x0102040810204080ULL) >> 56);
}

}  // namespace

BitMask bitMaskFromArray(const MaskArray& array, std::size_t index) {
  if (array.ndim() != 2)
    throw pybind11::value_error("masks[" + std::to_string(index) + "] must be a 2-D array (got " +
                                std::to_string(array.ndim()) + " dimensions)");
  const int height = static_cast<int>(array.shape(0)), width = static_cast<int>(array.shape(1));
  BitMask mask(width, height);
  const std::uint8_t* pixels = array.data();
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    std::uint64_t* words = mask.row(y);
    int x = 0;
    for (; x + 64 <= width; x += 64) {
      std::uint64_t word = 0;
      for (int k = 0; k < 8; ++k) word |= static_cast<std::uint64_t>(insideBits(row + x + 8 * k)) << (8 * k);
      words[x >> 6] = word;
    }
    if (x < width) {
      std::uint64_t word = 0;
      for (int k = 0; x + k < width; ++k) word |= static_cast<std::uint64_t>(row[x + k] != 0) << k;
      words[x >> 6] = word;
    }
  }
  return mask;
}

}  // namespace tutrace::python
