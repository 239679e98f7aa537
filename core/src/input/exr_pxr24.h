// Private to tutrace_core: one channel of an OpenEXR PXR24 chunk, decoded without
// OpenEXR. The chunk is one zlib stream of the rows in order; in each row every channel
// in the list's order stores its samples' differences to the sample before (the first to
// 0) as byte planes, most significant first: four planes for a uint, two for a half,
// three for a float, whose low byte was rounded away when the file was written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "input/exr_zip.h"

namespace tutrace::detail {

// Which channel of the chunk: its type (1 half, 2 float) and the planes of the channels
// before it and of the whole row, per pixel.
struct Pxr24Channel {
  int type = 2;
  std::int64_t planes_before = 0, pixel_planes = 3;
};

// Byte planes a sample of this channel type takes in a PXR24 chunk.
int pxr24Planes(int type);

class Pxr24ChunkDecoder {
 public:
  // The channel's samples of a chunk of `width` x `rows` pixels as OpenEXR stores them
  // uncompressed (little-endian, row after row, width samples a row), or nullptr when
  // the stream does not inflate to exactly the chunk's planes. Valid until the next call.
  const unsigned char* decode(const unsigned char* packed, std::size_t packed_bytes, std::int64_t width,
                              std::int64_t rows, const Pxr24Channel& channel);

 private:
  ZipChunkInflater inflater_;
  std::vector<unsigned char> samples_;
};

}  // namespace tutrace::detail
