// Metrics and QC overlays: rasterize the shape at every frame and compare with the masks.
#include "tutrace/metrics.h"

#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>

#include "support/parallel.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/raster.h"

namespace tutrace {

namespace {

// The shape's polygon at a frame, empty outside its lifetime.
Polygon shapeAt(const AnimatedShape& shape, int frame) {
  if (shape.keyframes.empty() || frame < shape.first_frame || frame > shape.last_frame) return {};
  return shape.outline(frame);
}

int zeroLengthEdges(const Polygon& polygon) {
  int count = 0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n && n > 1; ++i)
    if (distance(polygon[i], polygon[(i + 1) % n]) < 1e-9) ++count;  // 1e-9 px: "zero" up to rounding
  return count;
}

const BitMask& rawOrCleaned(const MaskSequence& masks, int i) {
  // A sequence built without raw masks is compared against the cleaned ones twice.
  return static_cast<std::size_t>(i) < masks.raw.size() ? masks.raw[static_cast<std::size_t>(i)]
                                                         : masks.cleaned[static_cast<std::size_t>(i)];
}

double perPixelE4(long long pixels, const MaskSequence& masks, int frames) {
  const double total = static_cast<double>(masks.width) * masks.height * frames;
  return total > 0.0 ? 1e4 * static_cast<double>(pixels) / total : 0.0;
}

}  // namespace

ShapeMetrics measureShape(const AnimatedShape& shape, const MaskSequence& masks) {
  return measureShapeSet(singleShapeSet(shape), masks);
}

ShapeMetrics measureShapeSet(const ShapeSet& set, const MaskSequence& masks) {
  ShapeMetrics metrics;
  const int frames = masks.frameCount();
  metrics.frames.resize(static_cast<std::size_t>(frames));
  detail::parallelFor(frames, [&](int i) {
    FrameMetrics& fm = metrics.frames[static_cast<std::size_t>(i)];
    fm.frame = masks.first_frame + i;
    const BitMask raster = rasterizeShapeSet(set, fm.frame);
    fm.error_pixels_raw = static_cast<long long>(rawOrCleaned(masks, i).countDifferent(raster));
    fm.error_pixels_cleaned = static_cast<long long>(masks.cleaned[static_cast<std::size_t>(i)].countDifferent(raster));
    for (std::size_t k = 0; k < set.shapes.size(); ++k) {
      if (!set.alive(k, fm.frame)) continue;
      const Polygon outline = set.shapes[k].outline(fm.frame);
      fm.crossings += static_cast<int>(findProperCrossings(outline).size());
      fm.zero_length_edges += zeroLengthEdges(outline);
    }
  });
  long long raw = 0, cleaned = 0;
  for (const FrameMetrics& fm : metrics.frames) {
    raw += fm.error_pixels_raw;
    cleaned += fm.error_pixels_cleaned;
    if (fm.crossings > 0) ++metrics.crossing_frames;
  }
  metrics.error_raw_e4 = perPixelE4(raw, masks, frames);
  metrics.error_cleaned_e4 = perPixelE4(cleaned, masks, frames);
  countShapeSetKeys(set, metrics);
  return metrics;
}

void countShapeSetKeys(const ShapeSet& set, ShapeMetrics& metrics) {
  metrics.vertex_count = 0;
  metrics.complexity = 0;
  std::set<int> key_frames;
  for (const AnimatedShape& shape : set.shapes) {
    metrics.vertex_count += shape.vertexCount();
    metrics.complexity += static_cast<long long>(shape.vertexCount()) * shape.keyframeCount();
    for (const Keyframe& key : shape.keyframes) key_frames.insert(key.frame);
  }
  metrics.keyframe_count = static_cast<int>(key_frames.size());
}

double polygonSequenceErrorE4(const std::vector<Polygon>& polygons, const MaskSequence& masks) {
  const int frames = masks.frameCount();
  if (static_cast<int>(polygons.size()) != frames)
    throw Error(ErrorKind::BadUsage, "polygonSequenceErrorE4: " + std::to_string(polygons.size()) +
                                         " polygons for " + std::to_string(frames) + " frames");
  std::vector<long long> errors(static_cast<std::size_t>(frames), 0);
  detail::parallelFor(frames, [&](int i) {  // frames are independent
    const BitMask raster = rasterizePolygon(polygons[static_cast<std::size_t>(i)], masks.width, masks.height);
    errors[static_cast<std::size_t>(i)] =
        static_cast<long long>(masks.cleaned[static_cast<std::size_t>(i)].countDifferent(raster));
  });
  long long total = 0;
  for (long long e : errors) total += e;
  return perPixelE4(total, masks, frames);
}

namespace {

using Rgb = std::array<std::uint8_t, 3>;

constexpr Rgb kBackground{24, 24, 28};
constexpr Rgb kMask{120, 120, 120};
constexpr Rgb kAdded{200, 70, 60};     // raster pixel outside the mask (the shape adds it)
constexpr Rgb kMissed{60, 110, 220};   // mask pixel outside the raster (the shape misses it)
constexpr Rgb kOutline{255, 225, 40};
constexpr Rgb kVertex{60, 255, 120};
constexpr Rgb kKeyVertex{255, 70, 255};
constexpr Rgb kKeyBorder{255, 150, 0};

class Image {
 public:
  Image(int width, int height)
      : width_(width), height_(height), data_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {}
  void put(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3;
    data_[i] = c[0];
    data_[i + 1] = c[1];
    data_[i + 2] = c[2];
  }
  // Samples the segment once per pixel step after clipping it to the image (a point at
  // (x, y) lands in pixel (floor x, floor y)).
  void line(Vec2 a, Vec2 b, Rgb c) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return;
    if (!clip(a, b)) return;
    const double steps = std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)));
    for (double s = 0.0; s <= steps; s += 1.0) {
      Vec2 p = steps > 0.0 ? lerp(a, b, s / steps) : a;
      put(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)), c);
    }
  }
  void dot(Vec2 p, Rgb c) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e9 || std::abs(p.y) > 1e9) return;
    const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) put(x + dx, y + dy, c);
  }
  const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  // Liang-Barsky clip of [a, b] to the image box (plus a pixel), so huge coordinates
  // never mean huge loops.
  bool clip(Vec2& a, Vec2& b) const {
    const double lo_x = -1.0, lo_y = -1.0, hi_x = width_ + 1.0, hi_y = height_ + 1.0;
    double t0 = 0.0, t1 = 1.0;
    const Vec2 d = b - a;
    const double p[4] = {-d.x, d.x, -d.y, d.y};
    const double q[4] = {a.x - lo_x, hi_x - a.x, a.y - lo_y, hi_y - a.y};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0.0) {
        if (q[i] < 0.0) return false;
        continue;
      }
      const double r = q[i] / p[i];
      if (p[i] < 0.0) t0 = std::max(t0, r); else t1 = std::min(t1, r);
      if (t0 > t1) return false;
    }
    const Vec2 a0 = a;
    a = a0 + t0 * d;
    b = a0 + t1 * d;
    return true;
  }
  int width_, height_;
  std::vector<std::uint8_t> data_;
};

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::vector<std::string> overlayPaths(const std::string& directory, const MaskSequence& masks) {
  std::vector<std::string> paths;
  for (int i = 0; i < masks.frameCount(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", masks.first_frame + i);
    paths.push_back((std::filesystem::path(directory) / name).string());
  }
  return paths;
}

void writeOverlays(const std::string& directory, const AnimatedShape& shape, const MaskSequence& masks) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw Error(ErrorKind::OutputFailed, "cannot create overlay folder " + directory + ": " + ec.message(), directory);
  const int width = masks.width, height = masks.height;
  const std::vector<std::string> paths = overlayPaths(directory, masks);
  for (int i = 0; i < masks.frameCount(); ++i) {
    const int frame = masks.first_frame + i;
    const std::string& path = paths[static_cast<std::size_t>(i)];

    // Pixels: the cleaned mask (the target) in grey, differences with the raster tinted.
    const Polygon polygon = shapeAt(shape, frame);
    const BitMask raster = rasterizePolygon(polygon, width, height);
    const BitMask& mask = masks.cleaned[static_cast<std::size_t>(i)];
    Image image(width, height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const bool in_mask = mask.get(x, y), in_shape = raster.get(x, y);
        image.put(x, y, in_mask == in_shape ? (in_mask ? kMask : kBackground) : (in_shape ? kAdded : kMissed));
      }
    const bool is_key = shape.hasKeyAt(frame);
    if (is_key) {
      const int border = std::max(2, std::min(width, height) / 100);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
          if (x < border || y < border || x >= width - border || y >= height - border) image.put(x, y, kKeyBorder);
    }
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k) image.line(polygon[k], polygon[(k + 1) % n], kOutline);
    for (Vec2 p : polygon) image.dot(p, is_key ? kKeyVertex : kVertex);

    std::string png;
    if (width <= 0 || height <= 0 ||
        stbi_write_png_to_func(appendBytes, &png, width, height, 3, image.data().data(), width * 3) == 0)
      throw Error(ErrorKind::OutputFailed, "cannot encode overlay " + path, path, frame);
    writeFileAtomically(path, png);
  }
}

}  // namespace tutrace
