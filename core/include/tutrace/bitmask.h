// A binary image stored at 1 bit per pixel (the only per-frame image Tutrace keeps).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tutrace {

class BitMask {
 public:
  BitMask() = default;
  BitMask(int width, int height) : width_(width), height_(height), words_per_row_((width + 63) / 64),
        words_(static_cast<std::size_t>(words_per_row_) * static_cast<std::size_t>(height), 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  // Out-of-range reads return false (outside the image is background).
  bool get(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
    return (words_[index(y, x)] >> (x & 63)) & 1u;
  }
  void set(int x, int y, bool value = true) {
    std::uint64_t bit = std::uint64_t{1} << (x & 63);
    if (value) words_[index(y, x)] |= bit; else words_[index(y, x)] &= ~bit;
  }

  std::size_t countSet() const;
  // Number of pixels set in exactly one of the two masks (sizes must match).
  std::size_t countDifferent(const BitMask& other) const;
  bool operator==(const BitMask& other) const {
    return width_ == other.width_ && height_ == other.height_ && words_ == other.words_;
  }

  const std::vector<std::uint64_t>& words() const { return words_; }
  int wordsPerRow() const { return words_per_row_; }
  // Row y's words, bit k of word i being pixel x = 64 i + k. Writers must leave the
  // bits past the width clear (countSet and operator== rely on it).
  const std::uint64_t* row(int y) const { return words_.data() + index(y, 0); }
  std::uint64_t* row(int y) { return words_.data() + index(y, 0); }
  // Sets pixels [x0, x1) of row y, a word at a time.
  void setSpan(int y, int x0, int x1);
  // Number of set pixels in [x0, x1) of row y.
  int countSpan(int y, int x0, int x1) const;

 private:
  std::size_t index(int y, int x) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(words_per_row_) + static_cast<std::size_t>(x >> 6);
  }
  int width_ = 0;
  int height_ = 0;
  int words_per_row_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace tutrace
