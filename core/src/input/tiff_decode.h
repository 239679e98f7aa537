// Private to tutrace_core: TIFF masks through libtiff: 8- and 16-bit unsigned and
// 32-bit float samples, grey, grey + alpha, RGB and RGBA, in strips or tiles, samples
// contiguous or in separate planes. A multi-page file is a sequence, one frame per page. libtiff reads the
// ByteSource through callbacks, its errors are kept per file (never printed), and its
// allocations are capped; the page's size is checked against the pixel limit before
// any row is read. Float samples are on a 0..1 scale.
#pragma once

#include <cstdint>
#include <functional>

#include "input/image_bytes.h"
#include "input/mask_decode.h"

namespace tutrace::detail {

// The file starts with a TIFF byte-order mark and magic number (classic or BigTIFF).
bool isTiff(const ByteSource& source);

// Decodes page options.page. Throws Error(BadInput) naming the file and frame: corrupt
// or truncated data, a missing page, an unsupported layout (palette, other sample
// sizes), a page over the pixel limit.
DecodedFrame decodeTiff(const ByteSource& source, const DecodeOptions& options);

// The number of pages (at most `limit`; more throws). Throws like decodeTiff.
int countTiffPages(const ByteSource& source, int limit);

// Reads page `page` of an 8- or 16-bit grey TIFF as a label map: on_row gets each row's
// values, in order. Throws like decodeTiff, and "not a label map (...)" for any other
// page. Returns the page's size.
FrameSize readTiffGreyRows(const ByteSource& source, int page, std::int64_t max_pixels,
                           const std::function<void(int y, const std::uint16_t* values)>& on_row);

// The size of `page`, from its directory only.
FrameSize readTiffSize(const ByteSource& source, int page);

}  // namespace tutrace::detail
