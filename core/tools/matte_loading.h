// What `tutrace run` and `tutrace eval` do before and after the pipeline, shared with
// the Python module so both trace a shot the same way: the matte read as layers (binary
// masks, or one layer per object of a label map), the parameters from the preset and
// the typed values, and the plate's numbering and rate stamped on the traced set.
#pragma once

#include <vector>

#include "cli_options.h"
#include "tutrace/export.h"
#include "tutrace/progress.h"
#include "tutrace/shape_set_pipeline.h"

namespace tutrace::cli {

// The matte as layers: one for binary masks, one per object of a label map.
struct LoadedMatte {
  std::vector<MatteLayer> layers;
  std::vector<Diagnostic> report;  // the label maps' own (ids found, gaps)
};

// Reads o.input as --labels, --object and the loader's options say.
LoadedMatte loadMatte(const Options& o, const Progress& progress);

// Every loading diagnostic; the cleaning's only for a single shape per object
// (`largest`: --shapes largest).
std::vector<Diagnostic> matteDiagnostics(const LoadedMatte& matte, bool largest);

// The preset's parameters for frames of this size, with the typed values and the
// untangling cap of `o` over them.
PipelineParams pipelineParams(const Options& o, const MaskSequence& masks);

// Stamps the threshold, the rate and the first frame number of `o` on the set and
// each shape, and makes the first source's result hold the set's first shape.
void stampPlate(ShapeSetResult& result, const Options& o, const FrameRate& fps);

}  // namespace tutrace::cli
