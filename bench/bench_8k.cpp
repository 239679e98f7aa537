// 8K memory bench: writes a 100-frame 7680 x 4320 mask sequence (gray PNG, zlib level
// 1) unless it is already there, then runs the default pipeline on it (load, clean,
// all four stages, write the shape) and prints the peak resident memory.
// Usage: tutrace-bench-8k [DIR] [FRAMES]   (default /tmp/tutrace_bench_8k, 100)
// The sequence is generated in a child process so its buffers never count in the
// pipeline's peak.
#include <stb_image_write.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tutrace/pipeline.h"
#include "tutrace/shape_json.h"

namespace {

constexpr int kWidth = 7680, kHeight = 4320;
constexpr double kPi = 3.14159265358979323846;

std::string framePath(const std::string& dir, int f) {
  char name[32];
  std::snprintf(name, sizeof name, "matte.%04d.png", 1001 + f);
  return dir + "/" + name;
}

// A wobbly blob crossing the frame (the tracked object), a small separate blob (a
// second component for the cleaning) and a hole inside the main blob.
void writeFrame(const std::string& path, int f, int frames) {
  std::vector<unsigned char> img(static_cast<std::size_t>(kWidth) * kHeight, 0);
  const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
  const double cx = 1800 + 4000 * t, cy = 2160 + 300 * std::sin(2 * kPi * t);
  const double rx = 1500, ry = 1200;
  for (int y = 0; y < kHeight; ++y) {
    unsigned char* row = img.data() + static_cast<std::size_t>(y) * kWidth;
    for (int x = 0; x < kWidth; ++x) {
      const double dx = (x - cx) / rx, dy = (y - cy) / ry;
      const double angle = std::atan2(dy, dx);
      const double r = 1.0 + 0.08 * std::sin(7 * angle + 6 * t) + 0.03 * std::sin(23 * angle - 9 * t);
      const double d2 = dx * dx + dy * dy;
      bool on = d2 <= r * r;
      if (d2 < 0.01) on = false;  // hole
      const double sx = x - (7000 - 3000 * t), sy = y - 500;
      if (sx * sx + sy * sy < 150.0 * 150.0) on = true;  // second component
      row[x] = on ? 255 : 0;
    }
  }
  if (!stbi_write_png(path.c_str(), kWidth, kHeight, 1, img.data(), kWidth)) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/tmp/tutrace_bench_8k";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 100;
  if (frames < 2) {
    std::fprintf(stderr, "usage: tutrace-bench-8k [DIR] [FRAMES >= 2]\n");
    return 2;
  }
  std::filesystem::create_directories(dir);
  bool present = true;
  for (int f = 0; f < frames && present; ++f) present = std::filesystem::exists(framePath(dir, f));
  if (!present) {
    const auto start = std::chrono::steady_clock::now();
    const pid_t child = ::fork();
    if (child == 0) {
      stbi_write_png_compression_level = 1;
      for (int f = 0; f < frames; ++f) {
        writeFrame(framePath(dir, f), f, frames);
        std::fprintf(stderr, "\rgenerating %d/%d", f + 1, frames);
      }
      std::fprintf(stderr, "\n");
      std::_Exit(0);
    }
    int status = 0;
    if (child < 0 || ::waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "generating the sequence failed\n");
      return 1;
    }
    std::printf("generated   %d frames %dx%d in %s (%.1fs)\n", frames, kWidth, kHeight, dir.c_str(), seconds(start));
  }

  using namespace tutrace;
  try {
    const auto start = std::chrono::steady_clock::now();
    SequenceParams sequence_params;
    sequence_params.frames = FrameRange{0, frames - 1};
    auto masks = std::make_shared<MaskSequence>(loadMaskSequence(dir, sequence_params));
    const double load_seconds = seconds(start);
    Pipeline pipeline(masks);
    const PipelineResult result = pipeline.run(PipelineParams{});
    saveShape(dir + "/shape.json", result.shape);
    struct rusage usage {};
    ::getrusage(RUSAGE_SELF, &usage);
    const double peak_mib = usage.ru_maxrss / 1024.0;  // KiB on Linux
    std::printf("frames      %d, %dx%d\n", masks->frameCount(), masks->width, masks->height);
    std::printf("shape       N = %d, K = %d\n", result.shape.vertexCount(), result.shape.keyframeCount());
    std::printf("time        load+clean %.1fs,", load_seconds);
    for (int s = 0; s < kStageCount; ++s) std::printf(" %s %.1fs%s", stageName(static_cast<Stage>(s)), result.stage_seconds[s], s + 1 < kStageCount ? "," : "\n");
    std::printf("total       %.1fs\n", seconds(start));
    std::printf("peak RSS    %.0f MiB (target < 2048 MiB): %s\n", peak_mib, peak_mib < 2048.0 ? "ok" : "OVER");
    return peak_mib < 2048.0 ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "tutrace-bench-8k: %s\n", e.what());
    return 1;
  }
}
