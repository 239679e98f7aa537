#include "input/exr_rle.h"

#include <cstring>

#include "input/exr_zip.h"

namespace tutrace::detail {

const unsigned char* RleChunkDecoder::decode(const unsigned char* packed, std::size_t packed_bytes,
                                             std::size_t raw_bytes) {
  if (expanded_.size() < raw_bytes) expanded_.resize(raw_bytes);
  if (raw_.size() < raw_bytes) raw_.resize(raw_bytes);
  std::size_t in = 0, out = 0;
  while (in < packed_bytes) {
    const auto count = static_cast<signed char>(packed[in++]);
    if (count < 0) {
      const auto literal = static_cast<std::size_t>(-count);
      if (literal > packed_bytes - in || literal > raw_bytes - out) return nullptr;
      std::memcpy(expanded_.data() + out, packed + in, literal);
      in += literal;
      out += literal;
    } else {
      const auto repeat = static_cast<std::size_t>(count) + 1;
      if (in == packed_bytes || repeat > raw_bytes - out) return nullptr;
      std::memset(expanded_.data() + out, packed[in++], repeat);
      out += repeat;
    }
  }
  if (out != raw_bytes) return nullptr;
  unpredictInterleaved(expanded_.data(), raw_bytes, raw_.data());
  return raw_.data();
}

}  // namespace tutrace::detail
