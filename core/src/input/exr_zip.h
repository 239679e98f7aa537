// Private to tutrace_core: OpenEXR's ZIP and ZIPS chunks undone (zlib, then the byte
// predictor and the split of the bytes into two halves), with libdeflate; the bare
// inflate for PXR24.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

struct libdeflate_decompressor;

namespace tutrace::detail {

class ZipChunkInflater {
 public:
  // The chunk's `raw_bytes` bytes as OpenEXR stores them uncompressed, or nullptr when
  // the data does not inflate to exactly that size. Valid until the next call.
  const unsigned char* inflate(const unsigned char* packed, std::size_t packed_bytes, std::size_t raw_bytes);

  // The zlib stream inflated to exactly `raw_bytes`, no filter undone (PXR24's planes), or
  // nullptr. Valid until the next call.
  const unsigned char* inflateOnly(const unsigned char* packed, std::size_t packed_bytes, std::size_t raw_bytes);

 private:
  struct FreeDecompressor {
    void operator()(libdeflate_decompressor* d) const;
  };
  std::unique_ptr<libdeflate_decompressor, FreeDecompressor> decompressor_;  // made at the first chunk
  std::vector<unsigned char> padded_, scratch_, raw_;
};

// The predictor and the split undone in one pass: `t` (inflated, `size` bytes) into `out`.
void unpredictInterleaved(const unsigned char* t, std::size_t size, unsigned char* out);

}  // namespace tutrace::detail
