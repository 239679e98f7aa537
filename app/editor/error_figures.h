// The shape's error as an artist reads it, worded the same wherever it is shown
// (status bar, parameters, diagnostics, QC legend): the area figure (mean |mask -
// raster| over pixels and frames x 1e4) beside the edge distance to the masks in px.
#pragma once

#include <string>

namespace tutrace::app {

struct PipelineSnapshot;
struct SnapshotFigures;

struct ErrorFigures {
  double area_e4 = 0.0;  // the whole set's, against the cleaned masks
  bool edge_measured = false;  // the edge figures are published after the shape
  double edge_mean = 0.0, edge_worst = 0.0;  // px, shape `shape`'s over the shot
  int worst_frame = -1;                      // where edge_worst is, or -1
};

// `figures` may be null (still being measured); `frame` >= 0 gives that frame's edge
// distance instead of the shot's.
ErrorFigures errorFigures(const PipelineSnapshot& snapshot, const SnapshotFigures* figures, int shape, int frame = -1);
// "area 0.12 e-4  edge 0.41 px mean, 2.30 px worst" ("edge measuring..." before the figures).
std::string errorText(const ErrorFigures& error);

}  // namespace tutrace::app
