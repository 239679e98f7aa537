#include "input/png_check.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace tutrace::detail {
namespace {

constexpr std::size_t kPieceBytes = 64 * 1024;

// Checks that every index of a palette image's rows names a palette entry: stb_image
// reads missing entries from uninitialised memory.
void checkPaletteRow(const PngPass& pass, const unsigned char* row, int depth, int palette_size, const ByteSource& source) {
  const int mask = (1 << depth) - 1;
  for (std::int64_t x = 0; x < pass.width; ++x) {
    const std::int64_t bit = x * depth;
    const int index = (row[static_cast<std::size_t>(bit / 8)] >> (8 - depth - bit % 8)) & mask;
    if (index >= palette_size)
      source.fail("corrupt PNG (a palette index of " + std::to_string(index) + ", the palette has " +
                  std::to_string(palette_size) + " colours)");
  }
}

// Inflates the IDAT stream piece by piece into a scratch buffer, counting the bytes;
// unfilters the rows when their content is checked (palette indices) or read.
class ImageDataCounter {
 public:
  ImageDataCounter(const ImageHeader& header, const ByteSource& source, PngImageReader* reader)
      : source_(source), expected_(pngImageDataBytes(header)), scratch_(kPieceBytes),
        size_text_(std::to_string(header.width) + "x" + std::to_string(header.height)) {
    if (inflateInit2(&stream_, header.png_raw_deflate ? -15 : 15) != Z_OK) source.fail("cannot start inflating PNG data");
    const bool indexed = header.png_color_type == 3;
    if (indexed || reader)
      rows_ = std::make_unique<PngUnfilter>(header, source, [this, indexed, reader, depth = header.png_depth](
                                                                const PngPass& pass, std::int64_t y, const unsigned char* row) {
        if (indexed) checkPaletteRow(pass, row, depth, palette_size_, source_);
        if (reader) reader->row(pass, y, row);
      });
  }
  ~ImageDataCounter() { inflateEnd(&stream_); }
  ImageDataCounter(const ImageDataCounter&) = delete;
  ImageDataCounter& operator=(const ImageDataCounter&) = delete;

  // A palette image: the palette its indices are checked against from here on.
  void setPaletteSize(int entries) { palette_size_ = entries; }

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
      if (rows_) rows_->feed(scratch_.data(), produced);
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
  std::unique_ptr<PngUnfilter> rows_;
  int palette_size_ = 0;
  std::int64_t inflated_ = 0;
  bool ended_ = false;
  bool seen_data_ = false;
};

// Sum of the IDAT chunks' lengths (a walk over the chunk headers only; the checked walk
// in checkPng reports any malformed chunk).
std::int64_t compressedImageDataBytes(const ByteSource& source) {
  std::int64_t total = 0;
  for (std::int64_t pos = 8; pos + 8 <= source.size();) {
    unsigned char head[8];
    source.read(pos, head, 8);
    const std::uint32_t length = bigEndian32(head);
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

bool inflateNeedsCounting(const ImageHeader& header, const ByteSource& source, const PngImageReader* reader) {
  if (reader || header.png_interlaced || header.png_color_type == 3) return true;  // palette indices are checked as rows inflate
  // Too little data to hold the image even at the best ratio: counted, so it is refused
  // as truncated before the decoder allocates the image.
  const std::int64_t most = compressedImageDataBytes(source) * kMaxDeflateRatio, expected = pngImageDataBytes(header);
  return most < expected || most > expected + kUncountedInflateSlack;
}

// The first 256 entries of a PLTE chunk (no index reaches past them), `n` bytes from
// `offset` at a time.
void keepPalette(std::vector<unsigned char>& palette, std::int64_t offset, const unsigned char* bytes, std::size_t n) {
  if (offset == 0) palette.clear();  // a second PLTE replaces the first, as for the index check
  const std::size_t room = 3 * 256 - std::min<std::size_t>(palette.size(), 3 * 256);
  palette.insert(palette.end(), bytes, bytes + std::min(n, room));
}

}  // namespace

void checkPng(const ImageHeader& header, const ByteSource& source, PngImageReader* reader) {
  const bool count_inflated = inflateNeedsCounting(header, source, reader);
  ImageDataCounter image_data(header, source, reader);
  std::vector<unsigned char> piece(kPieceBytes);
  int palette_entries = 0;
  std::int64_t pos = 8;
  while (pos + 8 <= source.size()) {
    unsigned char head[8];
    source.read(pos, head, 8);
    const std::uint32_t length = bigEndian32(head);
    std::string type;
    for (int i = 4; i < 8; ++i) type += std::isalpha(head[i]) ? static_cast<char>(head[i]) : '?';
    if (length > 0x7fffffffu) source.fail("corrupt PNG (bad length in chunk " + type + ")");
    if (pos + 12 + std::int64_t{length} > source.size())
      source.fail("truncated PNG (chunk " + type + " cut short: " + std::to_string(source.size()) + " bytes in file)");
    const bool is_data = type == "IDAT";
    if (type == "PLTE") palette_entries = static_cast<int>(length / 3);
    if (is_data && header.png_color_type == 3) {
      if (palette_entries == 0) source.fail("corrupt PNG (a palette image with no PLTE chunk before its data)");
      image_data.setPaletteSize(palette_entries);
    }
    std::uint32_t crc = static_cast<std::uint32_t>(::crc32(0L, head + 4, 4));
    for (std::int64_t done = 0; done < length;) {
      const std::size_t n = source.read(pos + 8 + done, piece.data(), std::min<std::size_t>(piece.size(), length - done));
      crc = static_cast<std::uint32_t>(::crc32(crc, piece.data(), static_cast<uInt>(n)));
      if (is_data && count_inflated) image_data.feed(piece.data(), n);
      if (type == "PLTE" && reader) keepPalette(reader->palette, done, piece.data(), n);
      done += static_cast<std::int64_t>(n);
    }
    unsigned char stored[4];
    source.read(pos + 8 + length, stored, 4);
    if (crc != bigEndian32(stored)) source.fail("corrupt PNG (bad CRC in chunk " + type + ")");
    if (type == "IEND") {
      if (count_inflated) image_data.finish();
      return;
    }
    pos += 12 + std::int64_t{length};
  }
  source.fail("truncated PNG (no IEND chunk; " + std::to_string(source.size()) + " bytes in file)");
}

}  // namespace tutrace::detail
