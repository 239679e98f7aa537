// Writes the seed corpora of fuzz_exr_decode, fuzz_tiff_decode and fuzz_video_decode
// (plain executable, not a fuzzer): small files written with OpenEXR, libtiff and
// libavcodec, each behind the option byte the targets read first.
// Usage: tutrace-fuzz-input-seeds CORPUS_DIR (fuzz/corpus).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "matte_writers.h"

namespace {

namespace fs = std::filesystem;
using namespace tutrace::testing;

constexpr int kW = 16, kH = 12;

float level(int x, int y) { return (x > 3 && x < 12 && y > 2 && y < 9) ? 1.0f : x == 3 ? 0.5f : 0.0f; }

// Moves `file` into `dir` behind the option byte `options`.
void seed(const fs::path& file, const fs::path& dir, unsigned char options) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  fs::create_directories(dir);
  std::ofstream out(dir / file.filename(), std::ios::binary);
  out.put(static_cast<char>(options));
  out << bytes;
  fs::remove(file);
}

std::vector<float> plane(int w, int h) {
  std::vector<float> v;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) v.push_back(level(x, y));
  return v;
}

TiffPage tiffPage(int channels, int bits) {
  TiffPage p{kW, kH, channels, bits, {}};
  const double full = bits == 8 ? 255 : bits == 16 ? 65535 : 1;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < channels; ++c) p.samples.push_back(level(x, y) * full);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const fs::path corpus = argv[1];
  const fs::path tmp = fs::temp_directory_path();
  const unsigned char half_threshold = 16 << 3;  // threshold 16/31, channel mode auto
  bool ok = true;

  const fs::path exr = corpus / "fuzz_exr_decode";
  ExrSpec scan{kW, kH, 0, 0, 0, 0, true, false, true, {{"A", plane(kW, kH)}, {"R", plane(kW, kH)}}};
  ok &= writeExr((tmp / "scanline_half.exr").string(), scan);
  seed(tmp / "scanline_half.exr", exr, half_threshold);
  ExrSpec tiled{kW, kH, 2, 1, 10, 8, false, true, false, {{"matte.A", plane(10, 8)}, {"Y", plane(10, 8)}}};
  ok &= writeExr((tmp / "tiled_float_window.exr").string(), tiled);
  seed(tmp / "tiled_float_window.exr", exr, half_threshold | 4);
  ExrSpec rgb{kW, kH, 0, 0, 0, 0, false, false, true, {{"B", plane(kW, kH)}, {"G", plane(kW, kH)}, {"R", plane(kW, kH)}}};
  ok &= writeExr((tmp / "rgb_float.exr").string(), rgb);
  seed(tmp / "rgb_float.exr", exr, half_threshold | 2);
  ExrSpec tiled_zip{kW, kH, 0, 0, 0, 0, true, true, true, {{"A", plane(kW, kH)}}};
  ok &= writeExr((tmp / "tiled_half_zip.exr").string(), tiled_zip);
  seed(tmp / "tiled_half_zip.exr", exr, half_threshold);
  ExrSpec piz{kW, kH, 0, 0, 0, 0, true, false, false, {{"A", plane(kW, kH)}}, true};
  ok &= writeExr((tmp / "scanline_half_piz.exr").string(), piz);
  seed(tmp / "scanline_half_piz.exr", exr, half_threshold);
  ExrSpec tiled_piz{kW, kH, 1, 2, 12, 9, false, true, false, {{"A", plane(12, 9)}, {"B", plane(12, 9)}}, true};
  ok &= writeExr((tmp / "tiled_float_piz.exr").string(), tiled_piz);
  seed(tmp / "tiled_float_piz.exr", exr, half_threshold);
  ExrSpec rle = piz;
  rle.compression = 1;  // RLE
  ok &= writeExr((tmp / "scanline_half_rle.exr").string(), rle);
  seed(tmp / "scanline_half_rle.exr", exr, half_threshold);
  ExrSpec pxr24{kW, kH, 0, 0, 0, 0, false, false, false, {{"A", plane(kW, kH)}, {"B", plane(kW, kH), 0}}};
  pxr24.compression = 5;  // PXR24, a uint channel beside the float matte
  ok &= writeExr((tmp / "scanline_float_pxr24.exr").string(), pxr24);
  seed(tmp / "scanline_float_pxr24.exr", exr, half_threshold);

  const fs::path tiff = corpus / "fuzz_tiff_decode";
  ok &= writeTiff((tmp / "grey8_two_pages.tif").string(), {tiffPage(1, 8), tiffPage(1, 8)});
  seed(tmp / "grey8_two_pages.tif", tiff, half_threshold | 4);
  ok &= writeTiff((tmp / "rgba16.tif").string(), {tiffPage(4, 16)});
  seed(tmp / "rgba16.tif", tiff, half_threshold);
  ok &= writeTiff((tmp / "grey_alpha_float.tif").string(), {tiffPage(2, 32)});
  seed(tmp / "grey_alpha_float.tif", tiff, half_threshold | 1);
  TiffPage tiled_planar = tiffPage(3, 8);
  tiled_planar.tiled = tiled_planar.planar = true;
  ok &= writeTiff((tmp / "rgb8_tiled_planar.tif").string(), {tiled_planar});
  seed(tmp / "rgb8_tiled_planar.tif", tiff, half_threshold);
  TiffPage planar = tiffPage(2, 16);
  planar.planar = true;
  ok &= writeTiff((tmp / "grey_alpha16_planar.tif").string(), {planar});
  seed(tmp / "grey_alpha16_planar.tif", tiff, half_threshold | 1);

  const fs::path video = corpus / "fuzz_video_decode";
  std::vector<VideoFrame> frames;
  for (int k = 0; k < 3; ++k) {
    VideoFrame f;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) f.luma.push_back(level((x + k) % kW, y) >= 0.5f ? 255 : 0);
    f.alpha = f.luma;
    frames.push_back(f);
  }
  const struct { const char* name; const char* codec; const char* format; } videos[] = {
      {"ffv1_gray.mkv", "ffv1", "gray"}, {"ffv1_yuva420p.mkv", "ffv1", "yuva420p"}, {"qtrle_argb.mov", "qtrle", "argb"},
      {"png_rgba.mov", "png", "rgba"}};
  for (const auto& v : videos) {
    std::string error;
    if (!writeVideo((tmp / v.name).string(), v.codec, v.format, kW, kH, 24, 1, frames, &error)) {
      std::fprintf(stderr, "%s: %s\n", v.name, error.c_str());
      ok = false;
      continue;
    }
    seed(tmp / v.name, video, half_threshold);
  }
  return ok ? 0 : 1;
}
