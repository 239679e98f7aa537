#include "tutrace/bitmask.h"

#include <bit>
#include <stdexcept>

namespace tutrace {

std::size_t BitMask::countSet() const {
  std::size_t count = 0;
  for (std::uint64_t w : words_) count += static_cast<std::size_t>(std::popcount(w));
  return count;
}

std::size_t BitMask::countDifferent(const BitMask& other) const {
  if (width_ != other.width_ || height_ != other.height_) throw std::logic_error("BitMask::countDifferent: size mismatch");
  std::size_t count = 0;
  for (std::size_t i = 0; i < words_.size(); ++i) count += static_cast<std::size_t>(std::popcount(words_[i] ^ other.words_[i]));
  return count;
}

}  // namespace tutrace
