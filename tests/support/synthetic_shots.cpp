#include "synthetic_shots.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "tutrace/geometry.h"
#include "tutrace/mask_cleaning.h"

namespace tutrace::synthetic {

namespace {

const double kPi = std::acos(-1.0);

// Samples `inside` at the centres of the pixels of [x0, x1) x [y0, y1) (clipped).
BitMask render(int width, int height, int x0, int y0, int x1, int y1, const std::function<bool(double, double)>& inside) {
  BitMask mask(width, height);
  for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(width, x1); ++x)
      if (inside(x + 0.5, y + 0.5)) mask.set(x, y);
  return mask;
}

BitMask renderAll(int width, int height, const std::function<bool(double, double)>& inside) {
  return render(width, height, 0, 0, width, height, inside);
}

// Distance from p to a polyline given by samples, and the index of the nearest segment.
double polylineDistance(double px, double py, const std::vector<double>& xs, const std::vector<double>& ys, int* r_segment) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const Vec2 p{px, py}, a{xs[i], ys[i]}, b{xs[i + 1], ys[i + 1]};
    const double d = pointSegmentDistance(p, a, b);
    if (d < best) { best = d; *r_segment = static_cast<int>(i); }
  }
  return best;
}

}  // namespace

MaskSequence assembleShot(std::vector<BitMask> frames) {
  MaskSequence s;
  if (frames.empty()) return s;
  s.width = frames[0].width();
  s.height = frames[0].height();
  s.channel_used = ChannelMode::Any;
  const BitMask* previous = nullptr;
  for (BitMask& raw : frames) {
    CleanResult clean = cleanMask(raw, previous);
    s.cleaned.push_back(std::move(clean.cleaned));
    s.raw.push_back(std::move(raw));
    s.paths.push_back("<generated>");
    previous = &s.cleaned.back();
  }
  return s;
}

BitMask withBoundaryNoise(const BitMask& clean, std::mt19937& rng) {
  std::bernoulli_distribution flip(0.3);
  BitMask noisy = clean;
  const int width = clean.width(), height = clean.height();
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      const bool v = clean.get(x, y);
      const bool edge = clean.get(x - 1, y) != v || clean.get(x + 1, y) != v || clean.get(x, y - 1) != v ||
                        clean.get(x, y + 1) != v;
      if (edge && flip(rng)) noisy.set(x, y, !v);
    }
  return noisy;
}

MaskSequence bendingBump(int frames, int width, int height) {
  std::vector<BitMask> out;
  const double sx = width / 480.0, sy = height / 264.0;
  for (int f = 0; f < frames; ++f) {
    const double t = f;
    const double x0 = 90 * sx, x1 = 390 * sx;
    const double amplitude = (18 + 8 * std::sin(t / 17.0)) * sy;
    const double thickness = 60 * sy;
    // Bump: appears and recedes every 25 frames, centred at a place that changes per cycle.
    const int cycle = f / 25;
    const double phase = (f % 25) / 25.0;
    const double bump_height = 28 * sy * std::pow(std::sin(kPi * phase), 2);
    const double bump_x = (150 + 47 * (cycle % 5)) * sx;
    const double bump_half = 18 * sx;
    auto centre = [&](double x) { return height * 0.55 + amplitude * std::sin(2 * kPi * (x - x0) / (220 * sx) - t / 6.0); };
    out.push_back(renderAll(width, height, [&](double x, double y) {
      const double cx = std::clamp(x, x0, x1);
      const double c = centre(cx);
      // A band with round caps.
      if (std::hypot(x - cx, y - c) <= thickness / 2) return true;
      if (std::abs(x - bump_x) < bump_half && bump_height > 0.5) {
        const double w = std::cos(kPi * (x - bump_x) / (2 * bump_half));
        const double top = centre(x) - thickness / 2;
        return y <= top + 1 && y >= top - bump_height * w * w;
      }
      return false;
    }));
  }
  return assembleShot(std::move(out));
}

MaskSequence closingSlot(int frames, int width, int height) {
  std::vector<BitMask> out;
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
    const double k = height / 240.0;
    const double cx = width * 0.5 + 20 * k * std::sin(2 * kPi * t), cy = height * 0.5;
    const double half_w = height * 0.3, half_h = height * 0.3;
    const double close = std::clamp(1.0 - t / 0.7, 0.0, 1.0);
    const double slot_half = 14.0 * k * close;  // 28 px wide at the start (at 240 px high), 0 at 70 %
    const double slot_bottom = half_h * 0.5;    // from the top edge down to here
    const double angle = 12.0 * kPi / 180;      // tilted, so no edge is pixel-aligned
    out.push_back(renderAll(width, height, [&](double x, double y) {
      const double u = std::cos(angle) * (x - cx) + std::sin(angle) * (y - cy);
      const double v = -std::sin(angle) * (x - cx) + std::cos(angle) * (y - cy);
      if (std::abs(u) > half_w || std::abs(v) > half_h) return false;
      return !(std::abs(u) < slot_half && v < slot_bottom);
    }));
  }
  return assembleShot(std::move(out));
}

MaskSequence noseProfile(int frames, int width, int height) {
  std::vector<BitMask> out;
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
    const double k = height / 240.0;
    const double cx = width * 0.45 + 10 * k * t, cy = height * 0.5, r = height * 0.3;
    const double nose = std::max(0.0, std::sin(4 * kPi * t)) * 40.0 * k;  // out, in, out, in
    const double nose_y = cy - 5 * k, nose_half = 16 * k;
    out.push_back(renderAll(width, height, [&](double x, double y) {
      const double dx = x - cx, dy = (y - cy) / 1.15;
      if (dx * dx + dy * dy <= r * r) return true;
      if (nose < 1.0 || y < nose_y - nose_half || y > nose_y + nose_half) return false;
      const double base = cx + std::sqrt(std::max(0.0, r * r - std::pow((y - cy) / 1.15, 2))) - 2;
      return x >= base && x <= base + nose * (1.0 - std::abs(y - nose_y) / nose_half);
    }));
  }
  return assembleShot(std::move(out));
}

MaskSequence crawlingWorm(int frames, int width, int height) {
  std::vector<BitMask> out;
  const double sx = width / 480.0, sy = height / 264.0;
  const int samples = 64;
  for (int f = 0; f < frames; ++f) {
    const double head = (160 + 0.9 * f) * sx;
    const double length = 170 * sx;
    std::vector<double> xs(samples), ys(samples), radius(samples);
    for (int i = 0; i < samples; ++i) {
      const double s = length * i / (samples - 1);
      // Travelling wave along the body, amplitude breathing over time.
      xs[i] = head - s;
      ys[i] = height * 0.5 + (14 + 4 * std::sin(f / 23.0)) * sy * std::sin(2 * kPi * s / (90 * sx) - f / 5.0);
      radius[i] = (13 - 7 * std::pow(static_cast<double>(i) / (samples - 1), 1.5)) * sy;
    }
    const int bx0 = static_cast<int>(head - length - 20), bx1 = static_cast<int>(head + 20);
    out.push_back(render(width, height, bx0, 0, bx1, height, [&](double x, double y) {
      int segment = 0;
      const double d = polylineDistance(x, y, xs, ys, &segment);
      return d <= radius[segment];
    }));
  }
  return assembleShot(std::move(out));
}

MaskSequence fastMover(int frames, int width, int height) {
  std::vector<BitMask> out;
  for (int f = 0; f < frames; ++f) {
    // Right at 40 px a frame, bouncing off the far side so the shape never leaves.
    const double travel = std::max(1.0, width - 400.0), along = std::fmod(40.0 * f, 2 * travel);
    const double cx = 200 + (along < travel ? along : 2 * travel - along), cy = height * 0.5 + 120 * std::sin(f / 6.0);
    const double angle = 3.0 * kPi / 180 * f, a = 170, b = 95;
    out.push_back(render(width, height, static_cast<int>(cx - a - 2), static_cast<int>(cy - a - 2),
                         static_cast<int>(cx + a + 2), static_cast<int>(cy + a + 2), [&](double x, double y) {
      const double dx = x - cx, dy = y - cy;
      const double u = std::cos(angle) * dx + std::sin(angle) * dy, v = -std::sin(angle) * dx + std::cos(angle) * dy;
      if ((u / a) * (u / a) + (v / b) * (v / b) > 1) return false;
      return !(u > a * 0.45 && std::abs(v) < 18);  // a notch cut into one end
    }));
  }
  return assembleShot(std::move(out));
}

MaskSequence outOfFrame(int frames, int width, int height) {
  std::vector<BitMask> out;
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
    const double k = height / 240.0;
    const double cx = width * 0.5 - width * 0.55 * std::sin(kPi * t), cy = height * 0.5;
    out.push_back(renderAll(width, height, [&](double x, double y) {
      const double a = std::atan2(y - cy, x - cx);
      const double r = k * (60 + 10 * std::sin(3 * a + 2 * kPi * t) + 6 * std::cos(5 * a));
      return std::hypot(x - cx, y - cy) <= r;
    }));
  }
  return assembleShot(std::move(out));
}

namespace {

// The blob of noisyBoundary, each frame passed through `finish`.
MaskSequence deformingBlob(int frames, int width, int height, const std::function<BitMask(const BitMask&)>& finish) {
  std::vector<BitMask> out;
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
    const double k = height / 240.0;
    const double cx = width * 0.45 + 40 * k * t, cy = height * 0.5;
    BitMask clean = renderAll(width, height, [&](double x, double y) {
      const double a = std::atan2(y - cy, x - cx);
      return std::hypot(x - cx, y - cy) <= k * (70 + 12 * std::sin(2 * a + kPi * t) + 5 * std::sin(5 * a - 2 * kPi * t));
    });
    out.push_back(finish(clean));
  }
  return assembleShot(std::move(out));
}

}  // namespace

MaskSequence noisyBoundary(int frames, int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  return deformingBlob(frames, width, height, [&](const BitMask& clean) { return withBoundaryNoise(clean, rng); });
}

MaskSequence cleanBoundary(int frames, int width, int height) {
  return deformingBlob(frames, width, height, [](const BitMask& clean) { return clean; });
}

void writePngSequence(const MaskSequence& masks, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::vector<unsigned char> pixels(static_cast<std::size_t>(masks.width) * masks.height);
  for (int f = 0; f < masks.frameCount(); ++f) {
    for (int y = 0; y < masks.height; ++y)
      for (int x = 0; x < masks.width; ++x) pixels[static_cast<std::size_t>(y) * masks.width + x] = masks.raw[f].get(x, y) ? 255 : 0;
    char name[16];
    std::snprintf(name, sizeof name, "%04d.png", f);
    const std::string path = (std::filesystem::path(dir) / name).string();
    if (!stbi_write_png(path.c_str(), masks.width, masks.height, 1, pixels.data(), masks.width))
      throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace tutrace::synthetic
