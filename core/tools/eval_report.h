// The figures of `tutrace eval` and its JSON report (--json), measured once for the
// command line's text and its report, and for the Python module's Result.metrics.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "run_steps.h"
#include "tutrace/metrics.h"
#include "tutrace/motion_metrics.h"

namespace tutrace::cli {

// One object's shapes against its own layer (label maps of several objects).
struct LayerError {
  int label = -1;
  double error_cleaned_e4 = 0.0;
  double error_raw_e4 = 0.0;
};

// What an artist sees of the whole set (--shapes all): every outline against the raw
// masks' boundaries, and the keys of all shapes.
struct SetFigures {
  DistanceStats edge;
  int keyframe_count = 0;  // frames holding a key of some shape
  int frames = 0;
  double keys_per_frame = 0.0;
  long long complexity = 0;  // N x K + 4 T over every shape
  long long stacked_points = 0;  // consecutive key points closer than kStackedPointPx, every shape
  std::size_t shape_count = 0;
};

struct Evaluation {
  std::vector<LayerError> layers;  // empty for a single layer
  ShapeMetrics metrics;            // the set against the masks, summed over the layers
  double cleaning_floor_e4 = 0.0;  // the cleaned masks against the raw ones
  double dense_error_e4 = 0.0;     // the first shape's dense contours against its masks
  std::size_t dense_max = 0;       // most vertices of a dense contour
  double dense_mean = 0.0;
  MotionMetrics motion;             // of the first shape
  std::optional<SetFigures> set;    // with --shapes all
};

// `result` as stampPlate leaves it, on the layers of `matte`.
Evaluation evaluate(const ShapeSetResult& result, const LoadedMatte& matte, const PipelineParams& params);

// The report's figures: everything `tutrace eval --json` writes but the input's name,
// the times outside the stages and the peak memory.
nlohmann::json evaluationReport(const Evaluation& evaluation, const ShapeSetResult& result, const LoadedMatte& matte,
                                const PipelineParams& params);

nlohmann::json distanceJson(const DistanceStats& d);

}  // namespace tutrace::cli
