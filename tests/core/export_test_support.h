// Support for the exporter tests: running programs (the tutrace CLI, python3,
// blender, chromium), the shots every round trip uses, and the per-frame comparison
// of a reader's picture with the core rasterizer.
#pragma once

#include <cmath>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "mask_test_support.h"
#include "real_data.h"
#include "tutrace/animated_shape.h"
#include "tutrace/bitmask.h"
#include "tutrace/geometry.h"
#include "tutrace/raster.h"
#include "tutrace/shape_json.h"

namespace tutrace::testing {

// A reader the test needs; missing means the test fails (scripts/deps.sh installs it).
inline bool haveProgram(const std::string& name) {
  return runCommand("command -v " + shellQuote(name) + " >/dev/null").exit_code == 0;
}

// The two shots of the round trips: the bundled sample and a real DAVIS sequence.
inline std::string sampleInput() { return std::string(TUTRACE_SOURCE_DIR) + "/assets/sample"; }
inline std::string realInput() { return (realDataFolder() / "blackswan").string(); }

// Every format written by ONE CLI call into `out`, numbered from 1001:
// shape.json, shape.lottie.json, shape.svg, shape.fxs, shape_nuke.py, shape_blender.py, frames/.
inline AnimatedShape exportEveryFormat(const std::string& input, const TempDir& out, const std::string& extra = "") {
  const CommandResult r = runCommand(
      shellQuote(TUTRACE_CLI_PATH) + " " + shellQuote(input) + " -q --first-frame 1001 " + extra + " -o " +
      shellQuote(out.file("shape.json")) + " --export lottie=" + shellQuote(out.file("shape.lottie.json")) +
      " --export svg=" + shellQuote(out.file("shape.svg")) + " --export silhouette=" + shellQuote(out.file("shape.fxs")) +
      " --export nuke=" + shellQuote(out.file("shape_nuke.py")) + " --export blender=" +
      shellQuote(out.file("shape_blender.py")) + " --export svg-frames=" + shellQuote(out.file("frames")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return loadShape(out.file("shape.json"));
}

// A 4-point square at 320 x 180 moving right, keyed at shape frames 3, 5 and 8 of the
// lifetime 0..11 (so frames 0-2 and 9-11 are holds), first file number 1001.
inline AnimatedShape smallShot() {
  AnimatedShape s;
  s.width = 320;
  s.height = 180;
  s.source_first_frame = 1001;
  s.first_frame = 0;
  s.last_frame = 11;
  s.keyframes = {{3, {{40, 50}, {100, 50}, {100, 110}, {40, 110}}},
                 {5, {{140, 80}, {200, 80}, {200, 140}, {140, 140}}},
                 {8, {{220.5, 50.25}, {280, 50}, {280, 110}, {220, 110}}}};
  return s;
}

// A reader's picture thresholded at half coverage: `value(x, y)` in 0..255.
template <class Value>
BitMask thresholdPicture(int width, int height, Value value) {
  BitMask mask(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (value(x, y) >= 128) mask.set(x, y);
  return mask;
}

// Pixels where a reader's picture disagrees with the core rasterizer, and the bound
// every round trip is held to: one pixel per vertex plus one per 16 px of outline, at
// least 2. Along a straight edge half coverage and centre sampling agree in theory; an
// anti-aliased reader decides a pixel at a corner, or one whose centre lies within a
// hair of an edge (its own sample positions, gamma), either way, and there are more
// of the latter the longer the outline.
struct FrameDisagreement {
  long long pixels = 0;
  long long bound = 0;
};

inline FrameDisagreement compareWithRasterizer(const BitMask& picture, const Polygon& polygon) {
  const BitMask reference = rasterizePolygon(polygon, picture.width(), picture.height());
  const long long outline = static_cast<long long>(std::ceil(perimeter(polygon) / 16.0));
  return {static_cast<long long>(picture.countDifferent(reference)),
          std::max<long long>(2, static_cast<long long>(polygon.size()) + outline)};
}

}  // namespace tutrace::testing
