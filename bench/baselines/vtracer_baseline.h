// VTracer baseline: every frame traced on its own by the npm package vtracer-wasm 0.1.0
// (binary colour mode, polygon mode, filterSpeckle 16 px area), driven by
// bench/vtracer/trace_polygons.mjs under Node, and its SVG read back as polygons.
#pragma once

#include <string>
#include <vector>

#include "paths.h"
#include "tutrace/bitmask.h"

namespace tutrace::baselines {

// Parses the <path> elements VTracer writes in polygon mode (absolute M/L/Z, several
// subpaths per path for holes, transform="translate(x,y)") into one polygon per
// subpath, in Tutrace's coordinates. Relative m/l/h/v and H/V are accepted too; any
// curve command or other transform throws std::runtime_error (not polygon output).
PathSet parseVtracerSvg(const std::string& svg);

struct VtracerSetup {
  std::string script;     // bench/vtracer/trace_polygons.mjs
  std::string cache_dir;  // where the npm package is installed on demand (outside the repo)
  std::string work_dir;   // temporary folder for the PNG frames and SVGs (removed after)
};

struct VtracerRun {
  bool ran = false;
  std::string note;                 // why it did not run
  std::vector<PathSet> frames;      // one per input mask
  double trace_seconds = 0.0;       // inside to_svg only, summed over frames (the script's figure)
  double wall_seconds = 0.0;        // the whole Node process (start-up, PNG decode, SVG write)
  std::string version;              // the installed package's version
  std::string node_version;
  std::string config_json;          // the options passed to to_svg, as the script printed them
};

// Writes each mask as an 8-bit PNG (foreground black on white: VTracer's binary mode
// keeps the dark pixels), runs the script once over the folder and parses every SVG.
// Node or npm missing: ran == false with a note; the script failing throws.
VtracerRun traceVtracer(const std::vector<BitMask>& masks, const VtracerSetup& setup);

}  // namespace tutrace::baselines
