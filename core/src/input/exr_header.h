// Private to tutrace_core: the header of an OpenEXR file, read without OpenEXR, so the
// declared windows, tiles and chunk tables are bounded (by the pixel limit and by the
// file's size) before OpenEXR or the chunk reader allocates anything for them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "input/image_bytes.h"

namespace tutrace::detail {

struct ExrChannel {
  std::string name;
  int type = 2;   // 0 uint, 1 half, 2 float
  int bytes = 4;  // per sample: 2 for half
  int x_sampling = 1, y_sampling = 1;
};

struct Box {
  std::int64_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  std::int64_t width() const { return x1 - x0 + 1; }
  std::int64_t height() const { return y1 - y0 + 1; }
};

// What the header declares, read without OpenEXR.
struct ExrHeader {
  Box data, display;
  std::vector<ExrChannel> channels;
  int compression = 0;
  bool tiled = false;
  std::int64_t tile_width = 0, tile_height = 0;
  int level_mode = 0;           // tiled: 0 one level, 1 mipmaps, 2 ripmaps
  std::int64_t table_offset = 0;  // where the chunk offset table starts
};

// The file starts with the OpenEXR magic number.
bool isExr(const ByteSource& source);

// Reads and checks the header; throws Error(BadInput) naming the file and frame for a
// corrupt, deep or multi-part file.
ExrHeader readExrHeader(const ByteSource& source);

// The windows, tiles, chunk table and chunk buffers fit `max_pixels` and the file.
void checkExrSizes(const ExrHeader& h, const ByteSource& source, std::int64_t max_pixels);

// Scanlines per chunk of a scanline file of this compression.
int linesPerChunk(int compression);

// A side clamped to what an int holds for messages and FrameSize.
int clampSide(std::int64_t side);

}  // namespace tutrace::detail
