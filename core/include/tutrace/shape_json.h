// The shape JSON ("tutrace-shape", version 1): the interchange file every exporter
// and the editor read. Required fields:
//   format, version, width, height, pixel_aspect, fps, source_first_frame,
//   first_frame, last_frame, closed, vertex_count, keyframes[{frame, points[[x,y]...]}], params{...}
// Points in pixels, origin top-left, y down. Keyframes sorted by frame, N points each.
#pragma once

#include <string>

#include "tutrace/animated_shape.h"

namespace tutrace {

std::string shapeToJson(const AnimatedShape& shape);

// Throws Error(BadInput) naming `source_name` and the problem for any schema violation
// (e.g. a source_first_frame beyond 2^53 either way, where exported frame numbers
// would stop being exact).
AnimatedShape shapeFromJson(const std::string& text, const std::string& source_name = "<json>");

// Atomic write; throws Error(OutputFailed) naming the file.
void saveShape(const std::string& path, const AnimatedShape& shape);
AnimatedShape loadShape(const std::string& path);

}  // namespace tutrace
