// Private to tutrace_core: decoding ONE label map image, a PNG (or a grey TIFF page)
// whose pixel values are object ids, into one 1-bit mask per object it shows. A palette PNG's ids are its
// true palette indices (a decoder that expands the palette to colours loses them, and
// two entries may share a colour), so the image data is inflated and unfiltered here,
// during the checks every PNG passes (png_check.h); a grey PNG's ids are its values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/bitmask.h"

namespace tutrace::detail {

struct LabelObject {
  int id = 0;
  std::optional<Rgb> colour;  // the palette entry of the id; none in a grey label map
  BitMask mask;               // the pixels of that id
};

struct LabelFrame {
  int width = 0;
  int height = 0;
  bool indexed = false;             // a palette PNG (else grey)
  std::vector<LabelObject> objects;  // the ids the frame shows, ascending; never id 0 (background)
};

// At most this many objects on one frame, and fewer on frames so large that their masks
// would pass kMaxObjectMaskBytes: a photo read as a label map would ask for thousands.
constexpr int kMaxObjectsPerFrame = 1024;
constexpr std::int64_t kMaxObjectMaskBytes = std::int64_t{4} << 30;

// Decodes `path` (shown as frame `frame` in messages; `page` of a multi-page TIFF, -1
// for the first). Label maps are palette PNGs (bit depths 1, 2, 4, 8, interlaced or
// not) and 8- or 16-bit grey PNGs and TIFF pages. Throws
// Error(BadInput) naming the file, the frame and the problem: any other image ("not a
// label map (...)"), the errors of the PNG checks (bad CRC, corrupt or short image data,
// an index past the palette, ...), a frame over `max_pixels`, too many objects.
LabelFrame decodeLabelFrame(const std::string& path, int frame, std::int64_t max_pixels, int page = -1);

// The same on the file's bytes, already read (`path` only names it in messages); the
// entry point of the label map fuzz target.
LabelFrame decodeLabelFrameFromMemory(const std::vector<unsigned char>& data, const std::string& path, int frame,
                                      std::int64_t max_pixels);

// Whether `path` is a palette PNG, from its header only. Throws Error(BadInput) for an
// unreadable file or header, like decoding.
bool isPalettePng(const std::string& path, int frame);

}  // namespace tutrace::detail
