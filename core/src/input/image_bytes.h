// Private to tutrace_core: the bytes of one image file, read on demand. A hostile
// file may declare a huge image in a few bytes, or be huge itself; reading it piece
// by piece lets the header and the size checks come before any large read or
// allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tutrace::detail {

// Integers stored at p in a file format's byte order.
inline std::uint32_t littleEndian16(const unsigned char* p) { return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8; }
inline std::uint32_t littleEndian32(const unsigned char* p) { return littleEndian16(p) | littleEndian16(p + 2) << 16; }
inline std::int32_t littleEndianInt32(const unsigned char* p) { return static_cast<std::int32_t>(littleEndian32(p)); }
inline std::uint64_t littleEndian64(const unsigned char* p) {
  return std::uint64_t{littleEndian32(p)} | std::uint64_t{littleEndian32(p + 4)} << 32;
}
inline std::uint32_t bigEndian32(const unsigned char* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

// Throws Error(BadInput) "PATH (frame N): problem" naming the file and the frame.
[[noreturn]] void failFrame(const std::string& path, int frame, const std::string& problem);

// An open file (read with pread, not owned) or a buffer in memory. Reads are
// positioned, so several readers may walk the same source.
class ByteSource {
 public:
  ByteSource(const unsigned char* data, std::size_t size, std::string path, int frame);
  ByteSource(int fd, std::int64_t size, std::string path, int frame);

  std::int64_t size() const { return size_; }
  // Up to `count` bytes at `offset`; fewer only at the end of the source. A read error
  // throws like fail().
  std::size_t read(std::int64_t offset, void* out, std::size_t count) const;
  const std::string& path() const { return path_; }
  int frame() const { return frame_; }
  [[noreturn]] void fail(const std::string& problem) const { failFrame(path_, frame_, problem); }

 private:
  const unsigned char* data_ = nullptr;
  int fd_ = -1;
  std::int64_t size_ = 0;
  std::string path_;
  int frame_ = 0;
};

// A regular file opened for reading, as a ByteSource; closed with this object. Throws
// like failFrame: cannot open, cannot read, not a regular file (a FIFO is refused
// without waiting for a writer).
class ImageFile {
 public:
  ImageFile(const std::string& path, int frame);
  ~ImageFile();
  ImageFile(const ImageFile&) = delete;
  ImageFile& operator=(const ImageFile&) = delete;
  const ByteSource& source() const { return source_; }

 private:
  ImageFile(std::pair<int, std::int64_t> opened, const std::string& path, int frame);
  int fd_ = -1;
  ByteSource source_;
};

// Sequential reading of a ByteSource through a small buffer.
class ByteReader {
 public:
  explicit ByteReader(const ByteSource& source, std::int64_t offset = 0);
  std::int64_t position() const { return buffer_start_ + static_cast<std::int64_t>(next_); }
  bool atEnd() const { return position() >= source_->size(); }
  // Copies up to `count` bytes; fewer only at the end.
  std::size_t read(void* out, std::size_t count);
  int byte();  // the next byte, or -1 at the end
  void skip(std::int64_t count);
  const ByteSource& source() const { return *source_; }

 private:
  bool refill();

  const ByteSource* source_;
  std::vector<unsigned char> buffer_;
  std::int64_t buffer_start_ = 0;  // source offset of buffer_[0]
  std::size_t filled_ = 0;
  std::size_t next_ = 0;
};

}  // namespace tutrace::detail
