// Private to tutrace_core: the direct path for the usual OpenEXR matte, one half or
// float channel of an uncompressed, RLE, ZIPS, ZIP, PIZ or PXR24 file (scanlines, or tiles
// of one level). Each chunk is read and decoded (exr_rle.h, exr_zip.h, exr_piz.h,
// exr_pxr24.h), and the one channel's
// samples are thresholded into the chunk's bits, then into the mask rows: no float
// image, no frame buffer. Recent chunks' bits are kept by their stored bytes, so the
// many identical chunks of a matte (empty and full tiles) decode once. Halves are
// compared as their bit patterns, which order like the values they stand for, so the
// mask is the one `float(value) >= threshold` gives.
#pragma once

#include <cstddef>
#include <cstdint>

#include "input/exr_header.h"
#include "tutrace/bitmask.h"

namespace tutrace::detail {

// Which samples of a half or float channel pass `value >= threshold`, the threshold
// above 0. The halves that pass are one range of bit patterns.
struct ExrSampleTest {
  bool half = true;
  float cut = 0.5f;
  std::uint16_t half_lo = 1, half_hi = 0;  // passing patterns [lo, hi]; lo > hi: none
};

ExrSampleTest exrSampleTest(bool half, double threshold);

// Tests `count` samples (little-endian halves or floats) into mask row `row` from pixel
// `x` on; the row is clear there.
void testExrSamples(const ExrSampleTest& test, const unsigned char* samples, std::int64_t count, std::uint64_t* row,
                    std::int64_t x);

// Whether channel `channel` can be tested as stored: half or float, on a little-endian
// machine, the threshold above 0 (so the pixels outside the data window, 0, stay background).
bool exrSamplesTestable(const ExrHeader& h, std::size_t channel, double threshold);

// Whether decodeExrChunks handles the file: testable, the channels sorted by name, and
// uncompressed, RLE, ZIPS, ZIP, PIZ or PXR24 scanlines or tiles of one level.
bool exrChunksFit(const ExrHeader& h, std::size_t channel, double threshold);

// Sets in `mask` (display window size, all clear) the pixels whose value of channel
// `channel` is >= threshold. false, without throwing, on a chunk that does not read as
// the header says (a bad offset, a chunk of another line, data that does not decode):
// then OpenEXR decodes the file and reports the problem in its own words. A read error
// throws Error(BadInput) naming the file and frame.
bool decodeExrChunks(const ExrHeader& h, std::size_t channel, double threshold, const ByteSource& source,
                     BitMask& mask);

}  // namespace tutrace::detail
