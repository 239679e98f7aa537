#include "tutrace/bitmask.h"

#include <algorithm>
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

namespace {

// Bits [lo, hi) of a word, 0 <= lo < hi <= 64.
std::uint64_t bitRange(int lo, int hi) {
  const std::uint64_t upto_hi = hi == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << hi) - 1;
  return upto_hi & ~((std::uint64_t{1} << lo) - 1);
}

// Calls f(word index, bit mask) for the words covering pixels [x0, x1) of a row.
template <typename F>
void forSpanWords(int x0, int x1, F f) {
  for (int x = x0; x < x1;) {
    const int word = x >> 6, end = std::min(x1, (word + 1) * 64);
    f(word, bitRange(x & 63, end - word * 64));
    x = end;
  }
}

}  // namespace

void BitMask::setSpan(int y, int x0, int x1) {
  std::uint64_t* words = row(y);
  forSpanWords(std::max(x0, 0), std::min(x1, width_), [&](int w, std::uint64_t bits) { words[w] |= bits; });
}

int BitMask::countSpan(int y, int x0, int x1) const {
  const std::uint64_t* words = row(y);
  int count = 0;
  forSpanWords(std::max(x0, 0), std::min(x1, width_), [&](int w, std::uint64_t bits) { count += std::popcount(words[w] & bits); });
  return count;
}

}  // namespace tutrace
