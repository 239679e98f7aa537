#include "input/exr_pxr24.h"

#include <cstring>

namespace tutrace::detail {

int pxr24Planes(int type) { return type == 0 ? 4 : type == 1 ? 2 : 3; }

const unsigned char* Pxr24ChunkDecoder::decode(const unsigned char* packed, std::size_t packed_bytes,
                                               std::int64_t width, std::int64_t rows, const Pxr24Channel& channel) {
  const auto row_bytes = static_cast<std::size_t>(width * channel.pixel_planes);
  const unsigned char* planes = inflater_.inflateOnly(packed, packed_bytes, row_bytes * static_cast<std::size_t>(rows));
  if (!planes) return nullptr;
  const auto w = static_cast<std::size_t>(width);
  const std::size_t sample_bytes = channel.type == 1 ? 2 : 4;
  samples_.resize(w * static_cast<std::size_t>(rows) * sample_bytes);
  unsigned char* out = samples_.data();
  for (std::int64_t r = 0; r < rows; ++r) {
    const unsigned char* p = planes + static_cast<std::size_t>(r) * row_bytes + static_cast<std::size_t>(channel.planes_before) * w;
    if (channel.type == 1) {
      std::uint16_t value = 0;
      for (std::size_t x = 0; x < w; ++x, out += 2) {
        value = static_cast<std::uint16_t>(value + ((p[x] << 8) | p[w + x]));
        out[0] = static_cast<unsigned char>(value);
        out[1] = static_cast<unsigned char>(value >> 8);
      }
    } else {
      std::uint32_t value = 0;
      for (std::size_t x = 0; x < w; ++x, out += 4) {
        value += (std::uint32_t{p[x]} << 24) | (std::uint32_t{p[w + x]} << 16) | (std::uint32_t{p[2 * w + x]} << 8);
        out[0] = static_cast<unsigned char>(value);
        out[1] = static_cast<unsigned char>(value >> 8);
        out[2] = static_cast<unsigned char>(value >> 16);
        out[3] = static_cast<unsigned char>(value >> 24);
      }
    }
  }
  return samples_.data();
}

}  // namespace tutrace::detail
