// tutrace-make-sample: writes the deterministic synthetic mask sequence used as
// assets/sample (24 PNG frames, 160x120, 8-bit gray 0/255): a rounded-rectangle blob
// that translates, rotates slightly and deforms, with a bump that grows out of its
// flat top side and recedes. Pure arithmetic, no randomness, so reruns are identical.
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr int kFrames = 24;

// Signed-distance test for a rounded rectangle of half-size (a, b), corner radius r.
bool insideRoundedRect(double u, double v, double a, double b, double r) {
  double qx = std::abs(u) - (a - r), qy = std::abs(v) - (b - r);
  double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  double inside = std::min(std::max(qx, qy), 0.0);
  return outside + inside <= r;
}

std::vector<unsigned char> renderFrame(int f) {
  const double pi = std::acos(-1.0);
  const double t = static_cast<double>(f) / (kFrames - 1);  // 0 .. 1 over the shot
  const double cx = 50.0 + 60.0 * t;                          // translate left to right
  const double cy = 64.0 + 6.0 * std::sin(pi * t);            // with a slight dip
  const double angle = 0.18 * std::sin(2.0 * pi * t);         // rotate back and forth (~10 degrees)
  const double a = 30.0 + 4.0 * std::sin(2.0 * pi * t);       // deform: stretch ...
  const double b = 20.0 - 2.5 * std::sin(2.0 * pi * t);       // ... and squash
  const double shear = 0.15 * std::sin(pi * t);
  const double bump = 14.0 * std::sin(pi * t);                // grows, peaks mid-shot, recedes
  const double bump_half_width = 12.0;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(kWidth * kHeight), 0);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      // Pixel centre into the blob's local frame (inverse rotation, then inverse shear).
      double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      double u = std::cos(angle) * dx + std::sin(angle) * dy;
      double v = -std::sin(angle) * dx + std::cos(angle) * dy;
      u -= shear * v;
      bool in = insideRoundedRect(u, v, a, b, 8.0);
      // The bump on the flat top side (v = -b): a raised cosine profile.
      if (!in && std::abs(u) < bump_half_width && v <= -b + 1.0) {
        double c = std::cos(pi * u / (2.0 * bump_half_width));
        in = v >= -b - bump * c * c;
      }
      if (in) pixels[static_cast<std::size_t>(y * kWidth + x)] = 255;
    }
  }
  return pixels;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\nwrites %d frames 0000.png .. %04d.png (%dx%d)\n", argv[0], kFrames,
                 kFrames - 1, kWidth, kHeight);
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(argv[1], ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", argv[1], ec.message().c_str());
    return 4;
  }
  for (int f = 0; f < kFrames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", f);
    const std::string path = (std::filesystem::path(argv[1]) / name).string();
    std::vector<unsigned char> pixels = renderFrame(f);
    if (!stbi_write_png(path.c_str(), kWidth, kHeight, 1, pixels.data(), kWidth)) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 4;
    }
  }
  return 0;
}
