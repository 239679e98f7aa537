#include "png_check.h"

#include <zlib.h>

#include <array>
#include <cctype>
#include <string>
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

  void feed(const unsigned char* data, std::size_t size) {
    seen_data_ = true;
    if (ended_) return;  // bytes after the end of the stream inflate to nothing: ignored
    stream_.next_in = const_cast<Bytef*>(data);
    stream_.avail_in = static_cast<uInt>(size);
    do {
      stream_.next_out = scratch_.data();
      stream_.avail_out = static_cast<uInt>(scratch_.size());
      const int status = inflate(&stream_, Z_NO_FLUSH);
      inflated_ += static_cast<std::int64_t>(scratch_.size() - stream_.avail_out);
      if (inflated_ > expected_)
        source_.fail("corrupt PNG (the image data inflates past the " + std::to_string(expected_) + " bytes a " +
                     size_text_ + " image holds)");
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
  std::int64_t inflated_ = 0;
  bool ended_ = false;
  bool seen_data_ = false;
};

}  // namespace

std::int64_t pngImageDataBytes(const ImageHeader& h) {
  const int bits = pngChannels(h.png_color_type) * h.png_depth;
  if (!h.png_interlaced) return passBytes(h.width, h.height, bits);
  // Adam7: origin and step of each pass.
  static constexpr int kPass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                      {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::int64_t total = 0;
  for (const auto& p : kPass)
    total += passBytes((std::int64_t{h.width} - p[0] + p[2] - 1) / p[2], (std::int64_t{h.height} - p[1] + p[3] - 1) / p[3], bits);
  return total;
}

void checkPng(const ImageHeader& header, const ByteSource& source) {
  ImageDataCounter image_data(header, source);
  std::vector<unsigned char> piece(kPieceBytes);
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
    std::uint32_t crc = static_cast<std::uint32_t>(::crc32(0L, head + 4, 4));
    for (std::int64_t done = 0; done < length;) {
      const std::size_t n = source.read(pos + 8 + done, piece.data(), std::min<std::size_t>(piece.size(), length - done));
      crc = static_cast<std::uint32_t>(::crc32(crc, piece.data(), static_cast<uInt>(n)));
      if (is_data) image_data.feed(piece.data(), n);
      done += static_cast<std::int64_t>(n);
    }
    unsigned char stored[4];
    source.read(pos + 8 + length, stored, 4);
    if (crc != be32(stored)) source.fail("corrupt PNG (bad CRC in chunk " + type + ")");
    if (type == "IEND") {
      image_data.finish();
      return;
    }
    pos += 12 + std::int64_t{length};
  }
  source.fail("truncated PNG (no IEND chunk; " + std::to_string(source.size()) + " bytes in file)");
}

}  // namespace tutrace::detail
