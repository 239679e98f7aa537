// Input decode bench: the time to decode one 854 x 480 matte frame as OpenEXR (a
// single A channel, half and float, ZIP, PIZ and uncompressed, scanline and tiled) against
// the same matte as an 8-bit grey PNG, side by side with the ratio to PNG. Decoding
// includes binarizing to the 1-bit mask, as the loader does for every frame.
// Usage: tutrace-bench-inputs [REPEATS]   (default 200; TUTRACE_BENCH_KEEP=1 keeps the files
// in the temporary folder)
#include <stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "input/mask_decode.h"
#include "matte_writers.h"

namespace {

namespace fs = std::filesystem;
constexpr int kWidth = 854, kHeight = 480;

// A soft-edged blob with a notch: an ordinary matte, mostly 0 and 1.
float matte(int x, int y) {
  const double dx = (x - 420.0) / 260.0, dy = (y - 250.0) / 170.0;
  const double d = std::sqrt(dx * dx + dy * dy) + 0.15 * std::sin(7.0 * std::atan2(dy, dx));
  return static_cast<float>(std::clamp((1.0 - d) * 40.0, 0.0, 1.0));
}

// Fastest of `repeats` decodes of `path`, in seconds: on a shared machine the other
// runs measure the scheduler.
double decodeSeconds(const std::string& path, int repeats) {
  std::vector<double> times;
  const tutrace::detail::DecodeOptions options;
  std::size_t check = 0;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const tutrace::detail::DecodedFrame frame = tutrace::detail::decodeFrame(path, 0, options);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    check += frame.color.countSet();
  }
  if (check == 0) std::fprintf(stderr, "%s decoded to an empty mask\n", path.c_str());
  return *std::min_element(times.begin(), times.end());
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const fs::path dir = fs::temp_directory_path() / "tutrace_bench_inputs";
  fs::create_directories(dir);
  std::vector<unsigned char> grey;
  std::vector<float> values;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      values.push_back(matte(x, y));
      grey.push_back(static_cast<unsigned char>(std::lround(255.0f * values.back())));
    }
  const std::string png = (dir / "matte.png").string();
  if (!stbi_write_png(png.c_str(), kWidth, kHeight, 1, grey.data(), kWidth)) return 1;
  struct Variant {
    const char* name;
    bool half, tiled, zip, piz;
  };
  const Variant variants[] = {{"EXR half ZIP scanline", true, false, true, false},
                              {"EXR half ZIP tiled", true, true, true, false},
                              {"EXR float ZIP scanline", false, false, true, false},
                              {"EXR float ZIP tiled", false, true, true, false},
                              {"EXR half PIZ scanline", true, false, false, true},
                              {"EXR half PIZ tiled", true, true, false, true},
                              {"EXR half uncompressed", true, false, false, false},
                              {"EXR float uncompressed", false, false, false, false}};
  const double png_seconds = decodeSeconds(png, repeats);
  std::printf("%-24s %9s %9s %8s\n", "input (854x480 matte)", "bytes", "ms/frame", "vs PNG");
  std::printf("%-24s %9lld %9.3f %8s\n", "PNG grey 8-bit", static_cast<long long>(fs::file_size(png)), png_seconds * 1e3, "1.00x");
  for (const Variant& v : variants) {
    tutrace::testing::ExrSpec spec;
    spec.width = kWidth;
    spec.height = kHeight;
    spec.half = v.half;
    spec.tiled = v.tiled;
    spec.zip = v.zip;
    spec.piz = v.piz;
    spec.channels = {{"A", values}};
    const std::string path = (dir / (std::string(v.name) + ".exr")).string();
    if (!tutrace::testing::writeExr(path, spec)) return 1;
    const double seconds = decodeSeconds(path, repeats);
    std::printf("%-24s %9lld %9.3f %7.2fx\n", v.name, static_cast<long long>(fs::file_size(path)), seconds * 1e3,
                seconds / png_seconds);
  }
  if (!std::getenv("TUTRACE_BENCH_KEEP")) fs::remove_all(dir);
  return 0;
}
