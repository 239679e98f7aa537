#include "masks.h"

#include <algorithm>
#include <string>

namespace tutrace::python {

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
    for (int x0 = 0; x0 < width; x0 += 64) {
      std::uint64_t word = 0;
      const int n = std::min(64, width - x0);
      for (int k = 0; k < n; ++k) word |= static_cast<std::uint64_t>(row[x0 + k] != 0) << k;
      words[x0 >> 6] = word;
    }
  }
  return mask;
}

}  // namespace tutrace::python
