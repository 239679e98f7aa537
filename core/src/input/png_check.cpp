#include "input/png_check.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tutrace::detail {
namespace {

constexpr std::size_t kPieceBytes = 64 * 1024;

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

int pngChannels(int color_type) {
  switch (color_type) {
    case 0: return 1;
    case 2: return 3;
    case 4: return 2;
    case 6: return 4;
    default: return 1;  // 3: palette indices
  }
}

std::int64_t passBytes(std::int64_t width, std::int64_t height, int bits_per_pixel) {
  if (width <= 0 || height <= 0) return 0;
  return height * (1 + (width * bits_per_pixel + 7) / 8);
}

// Adam7: origin and step of each pass.
constexpr int kAdam7[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4}, {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
constexpr int kWholeImage[1][4] = {{0, 0, 1, 1}};

// The width and height of each pass (one pass when not interlaced).
std::vector<std::pair<std::int64_t, std::int64_t>> passSizes(const ImageHeader& h) {
  std::vector<std::pair<std::int64_t, std::int64_t>> sizes;
  for (int p = 0; p < (h.png_interlaced ? 7 : 1); ++p) {
    const int* pass = h.png_interlaced ? kAdam7[p] : kWholeImage[0];
    sizes.emplace_back((std::int64_t{h.width} - pass[0] + pass[2] - 1) / pass[2], (std::int64_t{h.height} - pass[1] + pass[3] - 1) / pass[3]);
  }
  return sizes;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// Unfilters the rows of a palette image as they inflate, to check that every index
// names a palette entry: stb_image reads missing entries from uninitialised memory.
class PaletteIndexCheck {
 public:
  PaletteIndexCheck(const ImageHeader& h, const ByteSource& source) : depth_(h.png_depth), source_(source) {
    for (const auto& [w, rows] : passSizes(h))
      if (w > 0 && rows > 0) passes_.emplace_back(w, rows);
    startPass();
  }
  void setPaletteSize(int entries) { palette_size_ = entries; }

  void feed(const unsigned char* data, std::size_t size) {
    while (size > 0 && pass_ < passes_.size()) {
      const std::size_t n = std::min(size, row_.size() - filled_);
      std::copy(data, data + n, row_.begin() + static_cast<std::ptrdiff_t>(filled_));
      filled_ += n, data += n, size -= n;
      if (filled_ < row_.size()) return;
      checkRow();
      filled_ = 0;
      if (++row_in_pass_ == passes_[pass_].second) {
        ++pass_;
        startPass();
      }
    }
  }

 private:
  void startPass() {
    if (pass_ >= passes_.size()) return;
    const std::size_t bytes = static_cast<std::size_t>((passes_[pass_].first * depth_ + 7) / 8);
    row_.assign(bytes + 1, 0);
    previous_.assign(bytes + 1, 0);
    row_in_pass_ = 0;
  }

  void checkRow() {
    const int filter = row_[0];
    if (filter > 4) source_.fail("corrupt PNG (row filter type " + std::to_string(filter) + ")");
    for (std::size_t i = 1; i < row_.size(); ++i) {
      const int a = i > 1 ? row_[i - 1] : 0, b = previous_[i], c = i > 1 ? previous_[i - 1] : 0;
      const int predictor = filter == 1 ? a : filter == 2 ? b : filter == 3 ? (a + b) / 2 : filter == 4 ? paeth(a, b, c) : 0;
      row_[i] = static_cast<unsigned char>(row_[i] + predictor);
    }
    const int mask = (1 << depth_) - 1;
    for (std::int64_t x = 0; x < passes_[pass_].first; ++x) {
      const std::int64_t bit = x * depth_;
      const int index = (row_[1 + static_cast<std::size_t>(bit / 8)] >> (8 - depth_ - bit % 8)) & mask;
      if (index >= palette_size_)
        source_.fail("corrupt PNG (a palette index of " + std::to_string(index) + ", the palette has " +
                     std::to_string(palette_size_) + " colours)");
    }
    row_.swap(previous_);
  }

  const int depth_;
  const ByteSource& source_;
  int palette_size_ = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> passes_;  // width, rows
  std::size_t pass_ = 0;
  std::int64_t row_in_pass_ = 0;
  std::vector<unsigned char> row_, previous_;
  std::size_t filled_ = 0;
};

// Inflates the IDAT stream piece by piece into a scratch buffer, counting the bytes.
class ImageDataCounter {
 public:
  ImageDataCounter(const ImageHeader& header, const ByteSource& source)
      : source_(source), expected_(pngImageDataBytes(header)), scratch_(kPieceBytes),
        size_text_(std::to_string(header.width) + "x" + std::to_string(header.height)) {
    if (inflateInit2(&stream_, header.png_raw_deflate ? -15 : 15) != Z_OK) source.fail("cannot start inflating PNG data");
  }
  ~ImageDataCounter() { inflateEnd(&stream_); }
  ImageDataCounter(const ImageDataCounter&) = delete;
  ImageDataCounter& operator=(const ImageDataCounter&) = delete;

  // A palette image: its indices are checked against `entries` as the rows inflate.
  void checkPaletteIndices(const ImageHeader& header, int entries) {
    if (!palette_) palette_ = std::make_unique<PaletteIndexCheck>(header, source_);
    palette_->setPaletteSize(entries);
  }

  void feed(const unsigned char* data, std::size_t size) {
    seen_data_ = true;
    if (ended_) return;  // bytes after the end of the stream inflate to nothing: ignored
    stream_.next_in = const_cast<Bytef*>(data);
    stream_.avail_in = static_cast<uInt>(size);
    do {
      stream_.next_out = scratch_.data();
      stream_.avail_out = static_cast<uInt>(scratch_.size());
      const int status = inflate(&stream_, Z_NO_FLUSH);
      const std::size_t produced = scratch_.size() - stream_.avail_out;
      inflated_ += static_cast<std::int64_t>(produced);
      if (inflated_ > expected_)
        source_.fail("corrupt PNG (the image data inflates past the " + std::to_string(expected_) + " bytes a " +
                     size_text_ + " image holds)");
      if (palette_) palette_->feed(scratch_.data(), produced);
      if (status == Z_STREAM_END) {
        ended_ = true;
        return;
      }
      if (status == Z_BUF_ERROR) return;  // needs the next piece
      if (status != Z_OK)
        source_.fail(std::string("corrupt PNG (bad image data: ") + (stream_.msg ? stream_.msg : "inflate failed") + ")");
    } while (stream_.avail_in > 0 || stream_.avail_out == 0);
  }

  void finish() const {
    if (!seen_data_) source_.fail("corrupt PNG (no image data: no IDAT chunk)");
    if (!ended_ || inflated_ != expected_)
      source_.fail("truncated PNG (the image data inflates to " + std::to_string(inflated_) + " of the " +
                   std::to_string(expected_) + " bytes a " + size_text_ + " image holds)");
  }

 private:
  const ByteSource& source_;
  const std::int64_t expected_;
  std::vector<unsigned char> scratch_;
  std::string size_text_;
  z_stream stream_{};
  std::unique_ptr<PaletteIndexCheck> palette_;
  std::int64_t inflated_ = 0;
  bool ended_ = false;
  bool seen_data_ = false;
};

}  // namespace

std::int64_t pngImageDataBytes(const ImageHeader& h) {
  const int bits = pngChannels(h.png_color_type) * h.png_depth;
  std::int64_t total = 0;
  for (const auto& [w, rows] : passSizes(h)) total += passBytes(w, rows, bits);
  return total;
}

namespace {

// Sum of the IDAT chunks' lengths (a walk over the chunk headers only; the checked walk
// in checkPng reports any malformed chunk).
std::int64_t compressedImageDataBytes(const ByteSource& source) {
  std::int64_t total = 0;
  for (std::int64_t pos = 8; pos + 8 <= source.size();) {
    unsigned char head[8];
    source.read(pos, head, 8);
    const std::uint32_t length = be32(head);
    if (length > 0x7fffffffu) break;
    if (std::memcmp(head + 4, "IDAT", 4) == 0) total += length;
    if (std::memcmp(head + 4, "IEND", 4) == 0) break;
    pos += 12 + std::int64_t{length};
  }
  return total;
}

// Deflate inflates at most 1032 bytes per input byte. When even that cannot take the
// decoder more than this far past the image's own size, its inflate is bounded without
// a counting pass of ours (which costs as much as the decode): stb_image itself refuses
// a stream that inflates to fewer bytes than the image holds, and ignores bytes past its
// last row, as libpng does.
constexpr std::int64_t kMaxDeflateRatio = 1032;
constexpr std::int64_t kUncountedInflateSlack = 16LL << 20;

bool inflateNeedsCounting(const ImageHeader& header, const ByteSource& source) {
  if (header.png_interlaced || header.png_color_type == 3) return true;  // palette indices are checked as rows inflate
  // Too little data to hold the image even at the best ratio: counted, so it is refused
  // as truncated before the decoder allocates the image.
  const std::int64_t most = compressedImageDataBytes(source) * kMaxDeflateRatio, expected = pngImageDataBytes(header);
  return most < expected || most > expected + kUncountedInflateSlack;
}

}  // namespace

void checkPng(const ImageHeader& header, const ByteSource& source) {
  const bool count_inflated = inflateNeedsCounting(header, source);
  ImageDataCounter image_data(header, source);
  std::vector<unsigned char> piece(kPieceBytes);
  int palette_entries = 0;
  std::int64_t pos = 8;
  while (pos + 8 <= source.size()) {
    unsigned char head[8];
    source.read(pos, head, 8);
    const std::uint32_t length = be32(head);
    std::string type;
    for (int i = 4; i < 8; ++i) type += std::isalpha(head[i]) ? static_cast<char>(head[i]) : '?';
    if (length > 0x7fffffffu) source.fail("corrupt PNG (bad length in chunk " + type + ")");
    if (pos + 12 + std::int64_t{length} > source.size())
      source.fail("truncated PNG (chunk " + type + " cut short: " + std::to_string(source.size()) + " bytes in file)");
    const bool is_data = type == "IDAT";
    if (type == "PLTE") palette_entries = static_cast<int>(length / 3);
    if (is_data && header.png_color_type == 3) {
      if (palette_entries == 0) source.fail("corrupt PNG (a palette image with no PLTE chunk before its data)");
      image_data.checkPaletteIndices(header, palette_entries);
    }
    std::uint32_t crc = static_cast<std::uint32_t>(::crc32(0L, head + 4, 4));
    for (std::int64_t done = 0; done < length;) {
      const std::size_t n = source.read(pos + 8 + done, piece.data(), std::min<std::size_t>(piece.size(), length - done));
      crc = static_cast<std::uint32_t>(::crc32(crc, piece.data(), static_cast<uInt>(n)));
      if (is_data && count_inflated) image_data.feed(piece.data(), n);
      done += static_cast<std::int64_t>(n);
    }
    unsigned char stored[4];
    source.read(pos + 8 + length, stored, 4);
    if (crc != be32(stored)) source.fail("corrupt PNG (bad CRC in chunk " + type + ")");
    if (type == "IEND") {
      if (count_inflated) image_data.finish();
      return;
    }
    pos += 12 + std::int64_t{length};
  }
  source.fail("truncated PNG (no IEND chunk; " + std::to_string(source.size()) + " bytes in file)");
}

}  // namespace tutrace::detail
