// The product: one closed shape of N control points keyed at K keyframes, linear
// between keys and held outside them. This is what the JSON, the exporters and the
// editor read. Points are in pixels, origin top-left, y down (see geometry.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

struct Keyframe {
  int frame = 0;              // frame numbering of sequence_listing.h
  std::vector<Vec2> points;   // [vertex_count]
};

struct AnimatedShape {
  int width = 0;
  int height = 0;
  double pixel_aspect = 1.0;
  double fps = 24.0;
  long long source_first_frame = 0;  // number of the first input file (e.g. 1001)
  int first_frame = 0;               // lifetime, inclusive, in the frame numbering
  int last_frame = 0;
  bool closed = true;
  std::vector<Keyframe> keyframes;             // sorted by frame, each with vertexCount() points
  std::map<std::string, double> params;        // the parameters that made it

  int vertexCount() const { return keyframes.empty() ? 0 : static_cast<int>(keyframes.front().points.size()); }
  int keyframeCount() const { return static_cast<int>(keyframes.size()); }

  // The polygon at any (possibly fractional) frame: linear between the bracketing
  // keys, held before the first and after the last.
  Polygon evaluate(double frame) const;
};

}  // namespace tutrace
