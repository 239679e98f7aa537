// Private to tutrace_core: decoding ONE image file into 1-bit masks. The caller
// (mask_sequence.cpp) decides the channel for the whole sequence; this file only
// binarizes what it is asked for, so no decoded image outlives this call.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tutrace/bitmask.h"
#include "tutrace/mask_sequence.h"

namespace tutrace::detail {

struct DecodedFrame {
  int width = 0;
  int height = 0;
  int channels = 0;          // as stored in the file: 1 gray, 2 gray+alpha, 3 RGB, 4 RGBA
  int bits = 8;              // 8 or 16
  bool has_alpha = false;    // the file has an alpha channel
  bool alpha_non_opaque = false;  // some alpha value is below full scale
  // Channel::Alpha: the alpha mask (all set when the file has no alpha).
  // Channel::Luma / Any: that mask. Channel::Auto: the Any mask.
  BitMask color;
  // Channel::Auto only, and only when the file has alpha: the alpha mask, kept until
  // the sequence-wide decision is made.
  BitMask alpha;
  // What `color` tests when the decoder chose it itself (an OpenEXR channel, a video's
  // alpha or luma), as messages show it; empty: the sequence-wide decision applies.
  std::string test;
};

// How one frame is read: the channel (a mode, or an OpenEXR channel or layer name),
// the threshold, the pixel limit, and which page of a multi-page TIFF.
struct DecodeOptions {
  ChannelMode mode = ChannelMode::Auto;
  std::string channel_name;  // OpenEXR only; empty: `mode`
  double threshold = 0.5;
  std::int64_t max_pixels = SequenceParams{}.max_frame_pixels;
  int page = 0;
};

// Decodes `path` (shown as frame `frame` in messages). Throws Error(BadInput) naming the
// file, the frame and the problem: unreadable, not a regular file, empty, an unsupported
// format or variant, corrupt (including a PNG chunk with a bad CRC, which stb_image does
// not check), truncated, or over `max_pixels` (checked on the header, before anything
// is allocated for the image). See image_header.h for the formats.
DecodedFrame decodeFrame(const std::string& path, int frame, ChannelMode mode, double threshold,
                         std::int64_t max_pixels);

// The same on the file's bytes, already read (`path` only names it in messages); the
// entry point of the mask loader fuzz target.
DecodedFrame decodeFrameFromMemory(const std::vector<unsigned char>& data, const std::string& path, int frame,
                                   ChannelMode mode, double threshold, std::int64_t max_pixels);

// The same with every setting; OpenEXR and TIFF files are told apart from the other
// formats by their first bytes.
DecodedFrame decodeFrame(const std::string& path, int frame, const DecodeOptions& options);
DecodedFrame decodeFrameFromMemory(const std::vector<unsigned char>& data, const std::string& path, int frame,
                                   const DecodeOptions& options);

// Width and height from the header only (of `page` for a TIFF). Throws like decodeFrame.
FrameSize readFrameSize(const std::string& path, int frame, int page = 0);

}  // namespace tutrace::detail
