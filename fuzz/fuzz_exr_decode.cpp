// OpenEXR loader: file bytes -> header bounds -> OpenEXR -> 1-bit mask, in every channel
// mode and with a layer name. The only acceptable failure is Error(BadInput) naming the
// file and frame; a frame that decodes has the display window's size.
// Input: byte 0 as fuzzOptions reads it, bit 2 "read the layer `matte`"; the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_decoded_frame.h"
#include "input/exr_decode.h"
#include "tutrace/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  if (size < 1) return 0;
  detail::DecodeOptions options = fuzzOptions(data[0]);
  if (data[0] & 4) options.channel_name = "matte";
  const std::string path = "fuzz.exr";
  const detail::ByteSource source(data + 1, size - 1, path, 7);
  try {
    const detail::DecodedFrame d = detail::decodeExr(source, options);
    checkDecodedFrame(d, options);
    const FrameSize frame = detail::readExrSize(source);
    FUZZ_CHECK(frame.width == d.width && frame.height == d.height);
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadInput && e.path() == path && e.frame() == 7);
  }
  return 0;
}
