// Input decode bench: the time to decode one 854 x 480 matte frame as OpenEXR (a
// single A channel, half and float, every compression OpenEXR writes, scanline and tiled)
// against the same matte as an 8-bit grey PNG, side by side with the ratio to PNG.
// Decoding includes binarizing to the 1-bit mask, as the loader does for every frame. A
// second matte adds grain to every pixel, so no two chunks repeat (what a matte with
// detail everywhere costs); it is compared with its own PNG.
// Usage: tutrace-bench-inputs [REPEATS]   (default 200; TUTRACE_BENCH_KEEP=1 keeps the files
// in the temporary folder)
#include <OpenEXR/ImfCompression.h>
#include <stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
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

// A soft-edged blob with a notch: an ordinary matte, mostly 0 and 1. With `grain`, every
// pixel moves up to 0.1 towards the middle (by a hash of its position).
float matte(int x, int y, bool grain) {
  const double dx = (x - 420.0) / 260.0, dy = (y - 250.0) / 170.0;
  const double d = std::sqrt(dx * dx + dy * dy) + 0.15 * std::sin(7.0 * std::atan2(dy, dx));
  double value = std::clamp((1.0 - d) * 40.0, 0.0, 1.0);
  if (grain) {
    const std::uint32_t hash = (static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u) * 2654435761u;
    const double offset = 0.1 * static_cast<double>(hash >> 8) / static_cast<double>(1u << 24);
    value = value > 0.5 ? value - offset : value + offset;
  }
  return static_cast<float>(value);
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

struct Matte {
  std::vector<float> values;
  std::string png;
  double png_seconds = 0.0;
};

struct Variant {
  const char* name;
  bool half, tiled;
  Imf::Compression compression;
};

const Variant kVariants[] = {{"EXR half ZIP scanline", true, false, Imf::ZIP_COMPRESSION},
                             {"EXR half ZIP tiled", true, true, Imf::ZIP_COMPRESSION},
                             {"EXR float ZIP scanline", false, false, Imf::ZIP_COMPRESSION},
                             {"EXR float ZIP tiled", false, true, Imf::ZIP_COMPRESSION},
                             {"EXR half ZIPS scanline", true, false, Imf::ZIPS_COMPRESSION},
                             {"EXR half PIZ scanline", true, false, Imf::PIZ_COMPRESSION},
                             {"EXR half PIZ tiled", true, true, Imf::PIZ_COMPRESSION},
                             {"EXR float PIZ scanline", false, false, Imf::PIZ_COMPRESSION},
                             {"EXR half RLE scanline", true, false, Imf::RLE_COMPRESSION},
                             {"EXR half RLE tiled", true, true, Imf::RLE_COMPRESSION},
                             {"EXR float PXR24 scanline", false, false, Imf::PXR24_COMPRESSION},
                             {"EXR half B44 scanline", true, false, Imf::B44_COMPRESSION},
                             {"EXR half B44A scanline", true, false, Imf::B44A_COMPRESSION},
                             {"EXR half DWAA scanline", true, false, Imf::DWAA_COMPRESSION},
                             {"EXR half DWAB scanline", true, false, Imf::DWAB_COMPRESSION},
                             {"EXR half uncompressed", true, false, Imf::NO_COMPRESSION},
                             {"EXR float uncompressed", false, false, Imf::NO_COMPRESSION}};

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const fs::path dir = fs::temp_directory_path() / "tutrace_bench_inputs";
  fs::create_directories(dir);
  Matte mattes[2];
  for (int m = 0; m < 2; ++m) {
    std::vector<unsigned char> grey;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        mattes[m].values.push_back(matte(x, y, m == 1));
        grey.push_back(static_cast<unsigned char>(std::lround(255.0f * mattes[m].values.back())));
      }
    mattes[m].png = (dir / (m == 1 ? "grain.png" : "matte.png")).string();
    if (!stbi_write_png(mattes[m].png.c_str(), kWidth, kHeight, 1, grey.data(), kWidth)) return 1;
    mattes[m].png_seconds = decodeSeconds(mattes[m].png, repeats);
  }
  std::printf("%-24s %9s %9s %8s   %9s %9s %8s\n", "input (854x480 matte)", "bytes", "ms/frame", "vs PNG", "grain:bytes",
              "ms/frame", "vs PNG");
  const auto row = [&](const char* name, const std::string (&paths)[2]) {
    std::printf("%-24s", name);
    for (int m = 0; m < 2; ++m) {
      const double seconds = decodeSeconds(paths[m], repeats);
      std::printf("%s %9lld %9.3f %7.2fx", m == 1 ? "  " : "", static_cast<long long>(fs::file_size(paths[m])),
                  seconds * 1e3, seconds / mattes[m].png_seconds);
    }
    std::printf("\n");
  };
  row("PNG grey 8-bit", {mattes[0].png, mattes[1].png});
  for (const Variant& v : kVariants) {
    std::string paths[2];
    for (int m = 0; m < 2; ++m) {
      tutrace::testing::ExrSpec spec;
      spec.width = kWidth;
      spec.height = kHeight;
      spec.half = v.half;
      spec.tiled = v.tiled;
      spec.compression = v.compression;
      spec.channels = {{"A", mattes[m].values}};
      paths[m] = (dir / (std::string(v.name) + (m == 1 ? " grain" : "") + ".exr")).string();
      if (!tutrace::testing::writeExr(paths[m], spec)) return 1;
    }
    row(v.name, paths);
  }
  if (!std::getenv("TUTRACE_BENCH_KEEP")) fs::remove_all(dir);
  return 0;
}
