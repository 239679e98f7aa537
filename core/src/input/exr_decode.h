// Private to tutrace_core: OpenEXR masks (scanline and tiled, half, float and uint
// channels). The header is read first (exr_header.h). One half or float channel is
// tested as stored: read chunk by chunk when uncompressed, ZIP or PIZ (exr_chunks.h), else
// decoded by OpenEXR into a half or float buffer; several channels and uint channels
// OpenEXR decodes as floats. The mask tests `value >= threshold` (1.0 is full scale, as
// 255 is for an 8-bit PNG).
//
// The frame is the display window; pixels outside the data window are 0. Channels:
// --channel auto picks A, else Y, else R; a channel name (A, matte.R) picks that one; a
// layer name (matte) picks its A, else Y, else R. alpha is A (all opaque without one),
// luma is Rec.709 luma of R, G, B (else Y), any is max(R, G, B) (else Y).
#pragma once

#include <string>
#include <vector>

#include "input/exr_header.h"
#include "input/image_bytes.h"
#include "input/mask_decode.h"

namespace tutrace::detail {

// Decodes one OpenEXR frame. Throws Error(BadInput) naming the file and frame: a
// corrupt or truncated file, a deep or multi-part file, subsampled channels, a window
// over the pixel limit, a missing channel (naming it and listing the file's channels).
DecodedFrame decodeExr(const ByteSource& source, const DecodeOptions& options);

// The display window's size, from the header only.
FrameSize readExrSize(const ByteSource& source);

// The channel names of the file, in the header's order.
std::vector<std::string> exrChannelNames(const ByteSource& source);

}  // namespace tutrace::detail
