// Potrace baseline: every frame traced on its own by libpotrace (Debian libpotrace-dev,
// potracelib 1.16) in polygon mode, i.e. the library form of `potrace -a 0 -n`.
#pragma once

#include <string>
#include <vector>

#include "paths.h"
#include "tutrace/bitmask.h"

namespace tutrace::baselines {

struct PotraceOptions {
  int turdsize = 2;  // potrace's default: paths enclosing at most this many pixels are dropped
  // alphamax 0 (every vertex a corner) and opticurve off are fixed: that is polygon mode.
  // The turn policy stays potrace's default (minority).
};

// All paths of one frame (outer boundaries and holes, even-odd), one vertex per
// corner: in polygon mode each curve segment is a CORNER segment whose corner point
// c[1] is the polygon vertex; its end point c[2] is the midpoint of the next edge,
// which potrace's SVG backend also writes but which adds no shape.
PathSet tracePotrace(const BitMask& mask, const PotraceOptions& options = {});

// "potracelib 1.16" as the linked library reports it.
std::string potraceVersion();
// The options in words, for printing beside a table.
std::string potraceOptionsText(const PotraceOptions& options = {});

}  // namespace tutrace::baselines
