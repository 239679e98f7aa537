#include "editor/error_figures.h"

#include <cstdio>

#include "editor/pipeline_worker.h"

namespace tutrace::app {

ErrorFigures errorFigures(const PipelineSnapshot& snapshot, const SnapshotFigures* figures, int shape, int frame) {
  ErrorFigures error;
  error.area_e4 = snapshot.metrics.error_cleaned_e4;
  if (!figures || shape < 0 || shape >= static_cast<int>(figures->motion.size())) return error;
  const EdgeDistance& edge = figures->motion[static_cast<std::size_t>(shape)].edge;
  if (frame < 0) {
    error.edge_measured = true;
    error.edge_mean = edge.shot.mean;
    error.edge_worst = edge.shot.max;
    double worst = -1.0;
    for (const FrameEdgeDistance& e : edge.frames)
      if (e.distance.max > worst) worst = e.distance.max, error.worst_frame = e.frame;
    return error;
  }
  for (const FrameEdgeDistance& e : edge.frames)
    if (e.frame == frame) {
      error.edge_measured = true;
      error.edge_mean = e.distance.mean;
      error.edge_worst = e.distance.max;
      error.worst_frame = frame;
    }
  return error;
}

std::string errorText(const ErrorFigures& error) {
  char text[128];
  if (error.edge_measured)
    std::snprintf(text, sizeof text, "area %.2f e-4  edge %.2f px mean, %.2f px worst", error.area_e4, error.edge_mean,
                  error.edge_worst);
  else
    std::snprintf(text, sizeof text, "area %.2f e-4  edge measuring...", error.area_e4);
  return text;
}

}  // namespace tutrace::app
