// Private to tutrace_core: a video file as a mask sequence, through FFmpeg's libraries
// (libavformat reads the ByteSource through a custom AVIOContext; nothing is printed).
// Every frame of the first video stream, in order, numbered from 0. The mask is the
// alpha channel when the pixel format carries one, else luma (--channel auto); alpha,
// luma and any keep their meaning. Samples are read exactly as stored (up to 16 bits);
// limited-range luma is expanded to full range first; formats without plain samples
// (palettes, bit streams) go through libswscale.
#pragma once

#include <string>
#include <vector>

#include "input/image_bytes.h"
#include "input/mask_decode.h"
#include "tutrace/progress.h"

namespace tutrace::detail {

// A file name with a video extension (.mov, .mp4, .m4v, .mkv, .webm, .avi, .mxf, .nut).
bool isVideoPath(const std::string& path);

struct VideoInfo {
  int frames = 0;
  long long rate_numerator = 0;  // 0: the stream does not say
  long long rate_denominator = 1;
  int width = 0;
  int height = 0;
};

// The video stream's frame count (its packets, at most `limit`; more throws), rate and
// size. Throws Error(BadInput) naming the file: not a video, no video stream, corrupt.
VideoInfo probeVideo(const ByteSource& source, int limit);

// Decodes frames first..last in order (options.page is ignored). Throws
// Error(BadInput) naming the file and the frame: corrupt data, a frame of another
// size, a frame over the pixel limit, fewer frames than `last` + 1; Cancelled.
std::vector<DecodedFrame> decodeVideo(const ByteSource& source, const DecodeOptions& options, int first, int last,
                                      const Progress& progress);

}  // namespace tutrace::detail
