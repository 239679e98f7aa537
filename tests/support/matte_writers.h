// Writers of OpenEXR, TIFF and video mattes through the same libraries the loader reads
// them with, for the tests, the fuzz seeds and the input bench.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tutrace::testing {

// One channel's values over the data window, row by row.
struct ExrChannelData {
  std::string name;
  std::vector<float> values;
  int type = -1;  // an Imf::PixelType (0 uint: the values truncated, 1 half, 2 float); -1 as ExrSpec::half
};

struct ExrSpec {
  int width = 0, height = 0;             // the display window, from (0, 0)
  int data_x0 = 0, data_y0 = 0;          // the data window; data_width 0: the display window
  int data_width = 0, data_height = 0;
  bool half = false;                     // half channels, else float
  bool tiled = false;                    // tiles (16x16 unless tile_width says), else scanlines
  bool zip = true;                       // ZIP compression, else none
  std::vector<ExrChannelData> channels;
  bool piz = false;                      // PIZ compression, over `zip`
  int tile_width = 16, tile_height = 16;
  int compression = -1;                  // an Imf::Compression over `piz` and `zip`; -1: from them
};

// false if OpenEXR refused (the message in `error`).
bool writeExr(const std::string& path, const ExrSpec& spec, std::string* error = nullptr);

// One page: interleaved samples (8 or 16 bits: the integer values; float: as is).
struct TiffPage {
  int width = 0, height = 0;
  int channels = 1;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bits = 8;      // 8, 16, or 32 (float)
  std::vector<double> samples;
  bool tiled = false;   // 16x16 tiles, else strips of 8 rows
  bool planar = false;  // one plane per channel, else contiguous samples
};

bool writeTiff(const std::string& path, const std::vector<TiffPage>& pages);

// One video frame: luma (R = G = B for RGB formats) and alpha, one byte per pixel;
// alpha empty: opaque.
struct VideoFrame {
  std::vector<std::uint8_t> luma, alpha;
};

// Encodes `frames` with the libavcodec encoder `codec` (ffv1, qtrle, png, ...) in the
// pixel format `pixel_format` (yuva420p, gray, argb, ...), in the container the path's
// extension names. false if FFmpeg cannot (the reason in `error`).
bool writeVideo(const std::string& path, const std::string& codec, const std::string& pixel_format, int width, int height,
                int rate_numerator, int rate_denominator, const std::vector<VideoFrame>& frames,
                std::string* error = nullptr);

}  // namespace tutrace::testing
