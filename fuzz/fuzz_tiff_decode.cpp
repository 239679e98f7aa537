// TIFF loader: file bytes -> page count -> libtiff -> 1-bit mask of a page, in every
// channel mode. The only acceptable failure is Error(BadInput) naming the file and
// frame; a page that decodes has the size its directory declares.
// Input: byte 0 as fuzzOptions reads it, bit 2 "second page"; the rest is the file.
#include <cstddef>
#include <cstdint>

#include "fuzz_decoded_frame.h"
#include "input/tiff_decode.h"
#include "tutrace/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  if (size < 1) return 0;
  detail::DecodeOptions options = fuzzOptions(data[0]);
  options.page = data[0] & 4 ? 1 : 0;
  const std::string path = "fuzz.tif";
  const detail::ByteSource source(data + 1, size - 1, path, 7);
  try {
    const int pages = detail::countTiffPages(source, 16);
    FUZZ_CHECK(pages >= 1 && pages <= 16);
    const detail::DecodedFrame d = detail::decodeTiff(source, options);
    checkDecodedFrame(d, options);
    const FrameSize frame = detail::readTiffSize(source, options.page);
    FUZZ_CHECK(frame.width == d.width && frame.height == d.height);
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadInput && e.path() == path);
  }
  return 0;
}
