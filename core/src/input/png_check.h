// Private to tutrace_core: the checks a PNG passes before stb_image decodes it.
// stb_image checks no CRC (a bit flip in IDAT would decode to a wrong mask), pads a
// cut-short image stream, and inflates whatever the stream holds into memory (a 64x64
// image whose stream inflates to 1 GiB costs 1 GiB). So every chunk's CRC is checked,
// and the image data is inflated once into a small scratch buffer to check that it
// holds exactly the bytes the header declares: refused as soon as it passes them, and
// refused when it ends before. Nothing is allocated in proportion to the image.
#pragma once

#include <cstdint>

#include "input/image_bytes.h"
#include "input/image_header.h"

namespace tutrace::detail {

// Throws Error(BadInput) naming the file and frame: a bad CRC, a chunk cut short, no
// IEND, no image data, corrupt deflate data, or more or less image data than declared.
void checkPng(const ImageHeader& header, const ByteSource& source);

// Bytes of filtered image data (a filter byte per row, Adam7 passes when interlaced)
// a PNG of this header inflates to.
std::int64_t pngImageDataBytes(const ImageHeader& header);

}  // namespace tutrace::detail
