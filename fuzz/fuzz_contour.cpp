// Contour stage on fuzzed small masks: two random bitmaps (up to 32 x 32) -> cleaning
// -> dense contour -> matching -> the rest of the pipeline on the two frames.
// Input: width-1, height-1, d_max, err_max (one byte each), then the bits of mask A
// and mask B in raster order (missing bits are background).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "fuzz_check.h"
#include "tutrace/contour.h"
#include "tutrace/mask_cleaning.h"
#include "tutrace/matching.h"
#include "tutrace/pipeline.h"

namespace {

using namespace tutrace;

void checkContour(const DenseContour& c, const BitMask& mask, const ContourParams& params) {
  FUZZ_CHECK(c.boundary.empty() == (mask.countSet() == 0));
  if (c.boundary.empty()) return;
  FUZZ_CHECK(c.boundary == crackMidpoints(traceBoundaryCorners(mask)) && signedArea(c.boundary) > 0.0);
  FUZZ_CHECK(c.vertices.size() >= 3 && isSimple(c.vertices) && signedArea(c.vertices) > 0.0);
  // Inside the image grown by err_max: a collapse may place its vertex up to err_max
  // off the collapsed edge (towards a true corner), so a border corner can sit outside.
  const double margin = params.err_max + 1e-9;
  for (Vec2 p : c.vertices)
    FUZZ_CHECK(p.x >= -margin && p.y >= -margin && p.x <= mask.width() + margin && p.y <= mask.height() + margin);
  // Every traced point within err_max of the result (the decimation's promise).
  for (Vec2 p : c.boundary) {
    double best = INFINITY;
    for (std::size_t i = 0; i < c.vertices.size(); ++i)
      best = std::min(best, pointSegmentDistance(p, c.vertices[i], c.vertices[(i + 1) % c.vertices.size()]));
    FUZZ_CHECK(best <= params.err_max + 1e-6);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const int w = (data[0] & 31) + 1, h = (data[1] & 31) + 1;
  ContourParams params;
  params.d_max = 0.5 + data[2] / 8.0;    // 0.5 .. 32.4 px
  params.err_max = 0.25 + data[3] / 64.0;  // 0.25 .. 4.2 px
  std::size_t bit = 0;
  auto next = [&] {
    const std::size_t byte = 4 + bit / 8;
    const bool on = byte < size && ((data[byte] >> (bit % 8)) & 1u);
    ++bit;
    return on;
  };
  BitMask raw[2] = {BitMask(w, h), BitMask(w, h)};
  for (BitMask& m : raw)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) m.set(x, y, next());

  const CleanResult a = cleanMask(raw[0], nullptr);
  const CleanResult b = cleanMask(raw[1], &a.cleaned);
  const DenseContour ca = extractDenseContour(a.cleaned, params);
  const DenseContour cb = extractDenseContour(b.cleaned, params);
  checkContour(ca, a.cleaned, params);
  checkContour(cb, b.cleaned, params);
  if (ca.boundary.empty() || cb.boundary.empty()) return 0;

  const FrameMatch match = matchContours(ca.vertices, cb.vertices, MatchParams{});
  FUZZ_CHECK(match.forward.size() == ca.vertices.size() && match.backward.size() == cb.vertices.size());
  for (int j : match.forward) FUZZ_CHECK(j >= -1 && j < static_cast<int>(cb.vertices.size()));
  for (int i : match.backward) FUZZ_CHECK(i >= -1 && i < static_cast<int>(ca.vertices.size()));
  FUZZ_CHECK(std::isfinite(match.transform.angle) && std::isfinite(match.transform.translation.x) &&
             std::isfinite(match.transform.translation.y) && std::isfinite(match.rms_residual));

  // The remaining stages on the two frames: one shape, simple on both frames.
  auto masks = std::make_shared<MaskSequence>();
  masks->width = w;
  masks->height = h;
  masks->raw = {raw[0], raw[1]};
  masks->cleaned = {a.cleaned, b.cleaned};
  masks->paths = {"a.png", "b.png"};
  PipelineParams pipeline_params;
  pipeline_params.contour = params;
  Pipeline pipeline(masks);
  const PipelineResult result = pipeline.run(pipeline_params);
  const AnimatedShape& shape = result.shape;
  FUZZ_CHECK(shape.first_frame == 0 && shape.last_frame == 1 && !shape.keyframes.empty());
  for (int f = 0; f <= 1; ++f) {
    const Polygon p = shape.evaluate(f);
    FUZZ_CHECK(p.size() >= 3 && isSimple(p));
  }
  return 0;
}
