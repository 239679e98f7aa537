// What `tutrace run` and `tutrace eval` do before and after the pipeline, shared with
// the Python module so both trace a shot the same way: the matte read as the options
// say (tutrace/matte_loading.h), and the plate's numbering and rate stamped on the
// traced set.
#pragma once

#include "cli_options.h"
#include "tutrace/export.h"
#include "tutrace/matte_loading.h"
#include "tutrace/progress.h"
#include "tutrace/shape_set_pipeline.h"

namespace tutrace::cli {

// Reads o.input as --labels, --object and the loader's options say.
LoadedMatte loadMatte(const Options& o, const Progress& progress);

// Stamps the threshold, the rate and the first frame number of `o` on the set and
// each shape, and makes the first source's result hold the set's first shape.
void stampPlate(ShapeSetResult& result, const Options& o, const FrameRate& fps);

}  // namespace tutrace::cli
