// Video loader from memory (a custom AVIOContext): bytes -> demuxer -> frame count ->
// libavcodec -> 1-bit masks, in every channel mode. The only acceptable failure is
// Error(BadInput) naming the file; every decoded frame has the stream's size.
// Input: byte 0 as fuzzOptions reads it; the rest is the file.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_decoded_frame.h"
#include "input/video_decode.h"
#include "tutrace/error.h"
#include "tutrace/progress.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  if (size < 1) return 0;
  const detail::DecodeOptions options = fuzzOptions(data[0]);
  const std::string path = "fuzz.mov";
  const detail::ByteSource source(data + 1, size - 1, path, 0);
  try {
    const detail::VideoInfo info = detail::probeVideo(source, 64);
    FUZZ_CHECK(info.frames >= 1 && info.frames <= 64);
    const int last = std::min(info.frames - 1, 15);
    const std::vector<detail::DecodedFrame> frames = detail::decodeVideo(source, options, 0, last, Progress{});
    FUZZ_CHECK(static_cast<int>(frames.size()) == last + 1);
    for (const detail::DecodedFrame& d : frames) {
      checkDecodedFrame(d, options);
      FUZZ_CHECK(d.width == frames.front().width && d.height == frames.front().height);
    }
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadInput && e.path() == path);
  }
  return 0;
}
