// Private to tutrace_core: OpenEXR's RLE chunks undone without OpenEXR. RLE filters the
// bytes as ZIP does (the predictor and the split into two halves, exr_zip.h), then
// stores runs: a count byte c, then -c literal bytes when c < 0, else c + 1 copies of
// the one byte after it.
#pragma once

#include <cstddef>
#include <vector>

namespace tutrace::detail {

class RleChunkDecoder {
 public:
  // The chunk's `raw_bytes` bytes as OpenEXR stores them uncompressed, or nullptr when
  // the runs do not expand to exactly that size using exactly the packed bytes. Valid
  // until the next call.
  const unsigned char* decode(const unsigned char* packed, std::size_t packed_bytes, std::size_t raw_bytes);

 private:
  std::vector<unsigned char> expanded_, raw_;
};

}  // namespace tutrace::detail
