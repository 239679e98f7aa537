#include "eval_report.h"

#include <algorithm>

#include "tutrace/shape_set.h"

namespace tutrace::cli {
namespace {

// The set against the masks: each object's shapes against its own layer, summed.
ShapeMetrics measureLayers(const ShapeSet& set, const std::vector<MatteLayer>& layers, std::vector<LayerError>& each) {
  if (layers.size() == 1) return measureShapeSet(set, *layers.front().masks);
  ShapeMetrics total;
  for (const MatteLayer& layer : layers) {
    const ShapeMetrics m = measureShapeSet(shapesOfLabel(set, layer.label), *layer.masks);
    each.push_back({layer.label, m.error_cleaned_e4, m.error_raw_e4});
    if (total.frames.empty()) total = m;
    else
      for (std::size_t f = 0; f < total.frames.size(); ++f) {
        total.frames[f].error_pixels_raw += m.frames[f].error_pixels_raw;
        total.frames[f].error_pixels_cleaned += m.frames[f].error_pixels_cleaned;
        total.frames[f].crossings += m.frames[f].crossings;
      }
    if (&layer != &layers.front()) {
      total.error_raw_e4 += m.error_raw_e4;
      total.error_cleaned_e4 += m.error_cleaned_e4;
    }
  }
  total.crossing_frames = 0;
  for (const FrameMetrics& f : total.frames) total.crossing_frames += f.crossings > 0;
  countShapeSetKeys(set, total);
  return total;
}

SetFigures measureSetFigures(const ShapeSet& set, const MaskSequence& masks) {
  MaskSequence raw = masks;
  raw.cleaned = masks.raw;
  SetFigures figures;
  figures.edge = measureEdgeDistance(set, MaskBoundaries(raw)).shot;
  ShapeMetrics counts;
  countShapeSetKeys(set, counts);
  for (const AnimatedShape& shape : set.shapes) {
    const KeyCounts keys = countKeys(shape, masks.frameCount());
    figures.complexity += keys.complexity, figures.stacked_points += keys.stacked_points;
  }
  figures.keyframe_count = counts.keyframe_count;
  figures.frames = masks.frameCount();
  figures.keys_per_frame = static_cast<double>(counts.keyframe_count) / masks.frameCount();
  figures.shape_count = set.shapes.size();
  return figures;
}

nlohmann::json shapeSetJson(const ShapeSetResult& r) {
  nlohmann::json shapes = nlohmann::json::array();
  for (std::size_t i = 0; i < r.set.shapes.size(); ++i) {
    const AnimatedShape& shape = r.set.shapes[i];
    const ShapeSource& source = r.sources[i];
    nlohmann::json entry = {{"name", shape.name},
                            {"role", shapeRoleName(shape.role)},
                            {"parent", shape.role == ShapeRole::Hole ? nlohmann::json(shape.parent) : nlohmann::json()},
                            {"first_frame", shape.first_frame},
                            {"last_frame", shape.last_frame},
                            {"vertex_count", shape.vertexCount()},
                            {"keyframe_count", shape.keyframeCount()}};
    if (source.track >= 0) {
      const ComponentTrack& t = r.tracking[static_cast<std::size_t>(source.layer)]->tracks[static_cast<std::size_t>(source.track)];
      entry["starts"] = trackStartName(t.start);
      entry["ends"] = trackEndName(t.end);
    }
    shapes.push_back(std::move(entry));
  }
  return shapes;
}

void addMotionMetrics(const MotionMetrics& m, nlohmann::json& report) {
  nlohmann::json edge = distanceJson(m.edge.shot);
  edge["frames_without_shape"] = m.edge.frames_without_shape;
  edge["frames_without_mask"] = m.edge.frames_without_mask;
  report["edge_distance_px"] = std::move(edge);
  report["keys_per_frame"] = m.keys.keys_per_frame;
  report["transform_keys"] = m.keys.transform_keys;
  report["complexity_with_transform"] = m.keys.complexity;
  report["stacked_key_points"] = m.keys.stacked_points;
  report["mean_slide_px"] = m.motion.slide_px;
  report["mean_swim_px"] = m.motion.swim_px;
  report["jumps"] = {{"count", m.jumps.count}, {"frame_pairs", m.jumps.frames}, {"worst_ratio", m.jumps.worst_ratio}};
  report["half_frames"] = {{"measured", m.half_frames.measured},
                           {"crossing_frames", m.half_frames.crossing_frames},
                           {"astray_frames", m.half_frames.astray_frames},
                           {"worst_excess_px", m.half_frames.worst_excess_px}};
}

}  // namespace

nlohmann::json distanceJson(const DistanceStats& d) {
  return {{"mean", d.mean}, {"p95", d.p95}, {"p99", d.p99}, {"max", d.max}, {"samples", d.samples}};
}

Evaluation evaluate(const ShapeSetResult& r, const LoadedMatte& matte, const PipelineParams& params) {
  Evaluation e;
  const ShapeSource& primary = r.sources.front();
  const PipelineResult& result = primary.result;
  const MaskSequence& masks = *matte.layers.front().masks;
  e.metrics = measureLayers(r.set, matte.layers, e.layers);
  std::vector<Polygon> dense;
  std::size_t dense_total = 0;
  for (const DenseContour& c : *result.contours) {
    dense.push_back(c.vertices);
    e.dense_max = std::max(e.dense_max, c.vertices.size());
    dense_total += c.vertices.size();
  }
  e.dense_mean = static_cast<double>(dense_total) / static_cast<double>(result.contours->size());
  e.dense_error_e4 = polygonSequenceErrorE4(dense, *primary.masks);
  long long differing = 0;
  for (int f = 0; f < masks.frameCount(); ++f)
    differing += static_cast<long long>(masks.raw[f].countDifferent(masks.cleaned[f]));
  e.cleaning_floor_e4 = 1e4 * static_cast<double>(differing) / (static_cast<double>(masks.width) * masks.height * masks.frameCount());
  e.motion = measureMotion(result.shape, MaskBoundaries(*primary.masks), {rigidMotions(*result.matches), {}});
  if (params.shapes.mode == ShapesMode::All) e.set = measureSetFigures(r.set, masks);
  return e;
}

nlohmann::json evaluationReport(const Evaluation& e, const ShapeSetResult& r, const LoadedMatte& matte,
                                const PipelineParams& params) {
  const PipelineResult& result = r.sources.front().result;
  const MaskSequence& masks = *matte.layers.front().masks;
  const ShapeMetrics& metrics = e.metrics;
  nlohmann::json report;
  report["frames"] = masks.frameCount();
  report["first_frame"] = masks.first_frame;
  report["width"] = masks.width;
  report["height"] = masks.height;
  report["vertex_count"] = metrics.vertex_count;
  if (params.shapes.mode == ShapesMode::All) report["shapes"] = shapeSetJson(r);
  report["keyframe_count"] = metrics.keyframe_count;
  report["complexity"] = metrics.complexity;
  report["error_cleaned_e4"] = metrics.error_cleaned_e4;
  report["error_raw_e4"] = metrics.error_raw_e4;
  report["cleaning_floor_e4"] = e.cleaning_floor_e4;
  report["dense_contour_error_e4"] = e.dense_error_e4;
  report["dense_vertices_max"] = e.dense_max;
  report["dense_vertices_mean"] = e.dense_mean;
  report["untangled_vertices"] = result.untangled->cycle.vertexCount();
  report["crossing_frames"] = metrics.crossing_frames;
  addMotionMetrics(e.motion, report);
  if (e.set) {
    nlohmann::json figures;
    figures["edge_distance_px"] = distanceJson(e.set->edge);
    figures["keys_per_frame"] = e.set->keys_per_frame;
    figures["complexity_with_transform"] = e.set->complexity;
    figures["stacked_key_points"] = e.set->stacked_points;
    report["set"] = std::move(figures);
  }
  report["paths_generated"] = result.untangled->path_count;
  for (int s = 0; s < kStageCount; ++s) report["stage_seconds"][stageName(static_cast<Stage>(s))] = result.stage_seconds[s];
  nlohmann::json per_frame = nlohmann::json::array();
  auto edge = e.motion.edge.frames.begin();
  for (const FrameMetrics& f : metrics.frames) {
    per_frame.push_back({{"frame", f.frame}, {"error_pixels_cleaned", f.error_pixels_cleaned},
                         {"error_pixels_raw", f.error_pixels_raw}, {"crossings", f.crossings}});
    for (; edge != e.motion.edge.frames.end() && edge->frame <= f.frame; ++edge)
      if (edge->frame == f.frame) per_frame.back()["edge_distance_px"] = distanceJson(edge->distance);
  }
  report["per_frame"] = std::move(per_frame);
  report["warnings"] = nlohmann::json::array();
  for (const Diagnostic& d : matteDiagnostics(matte, params.shapes.mode == ShapesMode::Largest))
    if (d.severity == Severity::Warning) report["warnings"].push_back(d.message);
  return report;
}

}  // namespace tutrace::cli
