// The `tutrace` command line: batch runs and evaluation of the core pipeline.
// It is also the proof that core/ stands alone (no GL, no UI).
//
// Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 pipeline limit (untangling cap),
// 4 output could not be written or was refused.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_options.h"
#include "tutrace/atomic_file.h"
#include "tutrace/export.h"
#include "tutrace/label_maps.h"
#include "tutrace/metrics.h"
#include "tutrace/motion_metrics.h"
#include "tutrace/output_plan.h"
#include "tutrace/parameters.h"
#include "tutrace/pipeline.h"
#include "tutrace/shape_json.h"
#include "tutrace/shape_set_pipeline.h"

namespace {

using namespace tutrace;

using cli::Options;

struct PlannedOutput {
  const Exporter* exporter = nullptr;
  std::string path;
};

// Every output of the command line, formats resolved, checked before any work is done
// (output_plan.h), the input frames protected. A folder output's files are added once
// the frames are known (planFolderFiles).
std::vector<PlannedOutput> planOutputs(const Options& o, OutputPlan& files) {
  std::vector<PlannedOutput> plan;
  if (!o.output.empty()) {
    const Exporter* chosen = nullptr;
    if (!o.format.empty()) {
      chosen = findExporter(o.format);
      if (!chosen || chosen->writes_folder)
        throw Error(ErrorKind::BadUsage, "--format expects a file format of " + cli::exporterNames() + " (got \"" + o.format + "\")");
    } else {
      const std::vector<const Exporter*> candidates = exportersForPath(o.output);
      if (candidates.size() == 1) {
        chosen = candidates.front();
      } else if (candidates.empty()) {
        chosen = findExporter("json");  // any other extension: the shape JSON, as -o always wrote
      } else {
        std::string names;
        for (const Exporter* e : candidates) names += (names.empty() ? "" : "|") + std::string(e->name);
        throw Error(ErrorKind::BadUsage, "-o " + o.output + " needs --format " + names);
      }
    }
    plan.push_back({chosen, o.output});
  }
  for (const std::string& spec : o.exports) {
    const auto equals = spec.find('=');
    const Exporter* exporter = equals == std::string::npos ? nullptr : findExporter(spec.substr(0, equals));
    if (!exporter || equals + 1 >= spec.size())
      throw Error(ErrorKind::BadUsage, "--export expects FORMAT=PATH with FORMAT one of " + cli::exporterNames() +
                                           " (got \"" + spec + "\")");
    plan.push_back({exporter, spec.substr(equals + 1)});
  }
  files.protectSequence(o.input);
  for (const PlannedOutput& out : plan) {
    if (out.exporter->writes_folder) files.addFolder(out.path);
    else files.addFile(out.path);
  }
  if (!o.report_json.empty()) files.addFile(o.report_json);
  if (!o.overlay_dir.empty()) files.addFolder(o.overlay_dir);
  return plan;
}

// The files the folder outputs will hold, one per frame of the plate.
void planFolderFiles(const Options& o, const std::vector<PlannedOutput>& outputs, const MaskSequence& masks,
                     const ExportSettings& settings, OutputPlan& files) {
  for (const PlannedOutput& out : outputs)
    if (out.exporter->writes_folder)
      for (const std::string& file : exportedFiles(*out.exporter, out.path, masks.plateRange().first, masks.plateRange().last, settings))
        files.addFile(file);
  if (!o.overlay_dir.empty())
    for (const std::string& file : overlayPaths(o.overlay_dir, masks)) files.addFile(file);
}

double peakMemoryMiB() {
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

// True while the progress bar has left a line without its newline.
bool g_progress_line_open = false;

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void operator()(const std::string& stage, double fraction) {
    if (!enabled_) return;
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (percent == last_percent_ && stage == last_stage_) return;
    last_percent_ = percent;
    last_stage_ = stage;
    const int width = 30, filled = percent * width / 100;
    std::fprintf(stderr, "\r[%-*s] %3d%% %-20s", width, std::string(filled, '#').c_str(), percent, stage.c_str());
    g_progress_line_open = percent < 100;
    if (!g_progress_line_open) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  int last_percent_ = -1;
  std::string last_stage_;
};

void printVertexMotion(const VertexMotion& motion) {
  std::printf("motion      slide %.2f px/frame, swim %.2f px/frame (the vertices' motion after the frame's rigid motion: "
              "along the outline, in all)\n", motion.slide_px, motion.swim_px);
}

void printSummary(const MaskSequence& masks, const PipelineResult& r, const PipelineParams& p) {
  std::printf("frames      %d (%d..%d, source first frame %lld), %dx%d, channel %s\n", masks.frameCount(),
              masks.first_frame, masks.lastFrame(), masks.source_first_frame, masks.width, masks.height,
              channelModeName(masks.channel_used));
  std::printf("parameters  d_max %.3g px, err_max %.3g px, n_iter %d, l_max %d, w_base %.3g, theta_kf %.3g px\n",
              p.contour.d_max, p.contour.err_max, p.match.n_iter, p.spatial.l_max, p.spatial.w_base, p.temporal.theta_kf);
  const UntangleResult& u = *r.untangled;
  if (u.path_cap > 0)
    std::printf("untangling  paper: %lld animated vertices generated (cap %lld), %d in the cycle",
                static_cast<long long>(u.path_count), static_cast<long long>(u.path_cap), u.cycle.vertexCount());
  else
    std::printf("untangling  sequential: %d splits, %d retired, %d in the cycle", u.splits, u.retired,
                u.cycle.vertexCount());
  std::printf(u.repaired ? ", %d inserted to undo crossings\n" : "\n", u.repaired);
  std::printf("shape       N = %d vertices, K = %d keyframes, N x K = %lld control points\n", r.shape.vertexCount(),
              r.shape.keyframeCount(), static_cast<long long>(r.shape.vertexCount()) * r.shape.keyframeCount());
  if (!r.keysAddedForCrossing().empty())
    std::printf("keys        %zu keyframes added to avoid crossings in between\n", r.keysAddedForCrossing().size());
  std::printf("time       ");
  for (int s = 0; s < kStageCount; ++s) std::printf(" %s %.3fs%s", stageName(static_cast<Stage>(s)), r.stage_seconds[s], s + 1 < kStageCount ? "," : "\n");
}

// The lines of `tutrace eval` about what an artist sees (motion_metrics.h).
void printMotionMetrics(const MotionMetrics& m) {
  const DistanceStats& e = m.edge.shot;
  std::printf("edge        mean %.2f px, p95 %.2f, p99 %.2f, max %.2f (outline to the cleaned masks' boundaries, both ways)",
              e.mean, e.p95, e.p99, e.max);
  if (m.edge.frames_without_shape > 0) std::printf(", %d frames with foreground and no shape", m.edge.frames_without_shape);
  if (m.edge.frames_without_mask > 0) std::printf(", %d frames with a shape and no foreground", m.edge.frames_without_mask);
  std::printf("\n");
  std::printf("keys        K/F %.2f (%d of %d frames), transform keys %d, N x K + 4 T = %lld\n", m.keys.keys_per_frame,
              m.keys.point_keys, m.keys.frames, m.keys.transform_keys, m.keys.complexity);
  printVertexMotion(m.motion);
  std::printf("jumps       %lld vertex moves past 2 p99 + 3 px of the boundary's own motion, in %zu frame pairs; "
              "largest %.2f of that\n", m.jumps.count, m.jumps.frames.size(), m.jumps.worst_ratio);
  std::printf("half frames %zu of %d cross, %zu stray past 1 px + half the boundaries' motion (worst by %.2f px)\n",
              m.half_frames.crossing_frames.size(), m.half_frames.measured, m.half_frames.astray_frames.size(),
              m.half_frames.worst_excess_px);
}

nlohmann::json distanceJson(const DistanceStats& d) {
  return {{"mean", d.mean}, {"p95", d.p95}, {"p99", d.p99}, {"max", d.max}, {"samples", d.samples}};
}

void addMotionMetrics(const MotionMetrics& m, nlohmann::json& report) {
  nlohmann::json edge = distanceJson(m.edge.shot);
  edge["frames_without_shape"] = m.edge.frames_without_shape;
  edge["frames_without_mask"] = m.edge.frames_without_mask;
  report["edge_distance_px"] = std::move(edge);
  report["keys_per_frame"] = m.keys.keys_per_frame;
  report["transform_keys"] = m.keys.transform_keys;
  report["complexity_with_transform"] = m.keys.complexity;
  report["mean_slide_px"] = m.motion.slide_px;
  report["mean_swim_px"] = m.motion.swim_px;
  report["jumps"] = {{"count", m.jumps.count}, {"frame_pairs", m.jumps.frames}, {"worst_ratio", m.jumps.worst_ratio}};
  report["half_frames"] = {{"measured", m.half_frames.measured},
                           {"crossing_frames", m.half_frames.crossing_frames},
                           {"astray_frames", m.half_frames.astray_frames},
                           {"worst_excess_px", m.half_frames.worst_excess_px}};
}

void printDiagnostics(const std::vector<Diagnostic>& report) {
  for (const Diagnostic& d : report) {
    const char* tag = d.severity == Severity::Warning ? "warning" : d.severity == Severity::Error ? "error" : "note";
    std::fprintf(stderr, "%s: %s\n", tag, d.message.c_str());
  }
}

// The matte as layers: one for binary masks, one per object of a label map.
struct LoadedMatte {
  std::vector<MatteLayer> layers;
  std::vector<Diagnostic> report;  // the label maps' own (ids found, gaps)
};

LoadedMatte loadMatte(const Options& o, const Progress& progress) {
  const SequenceParams sequence = cli::sequenceParams(o);
  const bool labels = o.labels == "on" || (o.labels == "auto" && isLabelMapSequence(o.input));
  LoadedMatte matte;
  if (!labels) {
    if (o.object)
      throw Error(ErrorKind::BadUsage, "--object picks an object of a label map, and " + o.input +
                                           " is read as binary masks (palette PNGs are label maps; --labels on reads "
                                           "grey values as ids)");
    matte.layers.push_back({"object 1", -1, std::nullopt,
                            std::make_shared<MaskSequence>(loadMaskSequence(o.input, sequence, progress))});
    return matte;
  }
  std::optional<int> only;
  if (o.object) only = static_cast<int>(*o.object);
  LabelSequence loaded = loadLabelSequence(o.input, sequence, only, progress);
  matte.report = std::move(loaded.report);
  for (LabelLayer& layer : loaded.layers)
    matte.layers.push_back({"object " + std::to_string(layer.id), layer.id, layer.colour,
                            std::make_shared<MaskSequence>(std::move(layer.masks))});
  return matte;
}

// Every loading diagnostic; the cleaning's only for a single shape per object.
std::vector<Diagnostic> matteDiagnostics(const LoadedMatte& matte, bool largest) {
  std::vector<Diagnostic> all = matte.report;
  for (const MatteLayer& layer : matte.layers) {
    all.insert(all.end(), layer.masks->report.begin(), layer.masks->report.end());
    if (largest) all.insert(all.end(), layer.masks->cleaning_report.begin(), layer.masks->cleaning_report.end());
  }
  return all;
}

void printMatteReport(const LoadedMatte& matte, bool largest) { printDiagnostics(matteDiagnostics(matte, largest)); }

// The set against the masks: each object's shapes against its own layer, summed.
ShapeMetrics measureLayers(const ShapeSet& set, const std::vector<MatteLayer>& layers) {
  if (layers.size() == 1) return measureShapeSet(set, *layers.front().masks);
  ShapeMetrics total;
  for (const MatteLayer& layer : layers) {
    const ShapeMetrics m = measureShapeSet(shapesOfLabel(set, layer.label), *layer.masks);
    std::printf("object %-4d error %.3f x1e-4 vs its cleaned masks, %.3f vs its raw masks\n", layer.label,
                m.error_cleaned_e4, m.error_raw_e4);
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

// The shapes of a set, one line each: what it is, when it lives and why it starts and ends there.
void printShapeSet(const ShapeSetResult& r) {
  int fills = 0;
  long long complexity = 0;
  for (const AnimatedShape& shape : r.set.shapes) {
    fills += shape.role == ShapeRole::Fill;
    complexity += static_cast<long long>(shape.vertexCount()) * shape.keyframeCount();
  }
  std::printf("shapes      %zu (%d fills, %zu holes), N x K = %lld control points in all\n", r.set.shapes.size(), fills,
              r.set.shapes.size() - static_cast<std::size_t>(fills), complexity);
  for (std::size_t i = 0; i < r.set.shapes.size(); ++i) {
    const AnimatedShape& shape = r.set.shapes[i];
    const ShapeSource& source = r.sources[i];
    std::string why;
    if (source.track >= 0) {
      const ComponentTrack& t = r.tracking[static_cast<std::size_t>(source.layer)]->tracks[static_cast<std::size_t>(source.track)];
      why = std::string(trackStartName(t.start)) + " .. " + trackEndName(t.end);
    }
    std::printf("  %-22s %-4s frames %d..%d, N = %d, K = %d%s%s\n", shape.name.c_str(), shapeRoleName(shape.role),
                shape.first_frame, shape.last_frame, shape.vertexCount(), shape.keyframeCount(), why.empty() ? "" : ": ",
                why.c_str());
  }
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

// What an artist sees of the whole set: its outlines against the raw masks' boundaries
// (holes and every small part included), and the keys of all shapes. Also as JSON.
nlohmann::json printSetFigures(const ShapeSet& set, const MaskSequence& masks) {
  MaskSequence raw = masks;
  raw.cleaned = masks.raw;
  const EdgeDistance edge = measureEdgeDistance(set, MaskBoundaries(raw));
  const DistanceStats& e = edge.shot;
  std::printf("edge (all)  mean %.2f px, p95 %.2f, p99 %.2f, max %.2f (every shape's outline to the raw masks' boundaries, "
              "both ways)\n", e.mean, e.p95, e.p99, e.max);
  ShapeMetrics counts;
  countShapeSetKeys(set, counts);
  long long complexity = 0;
  for (const AnimatedShape& shape : set.shapes) complexity += countKeys(shape, masks.frameCount()).complexity;
  const double per_frame = static_cast<double>(counts.keyframe_count) / masks.frameCount();
  std::printf("keys (all)  K/F %.2f (%d of %d frames hold a key of some shape), N x K + 4 T = %lld over %zu shapes\n",
              per_frame, counts.keyframe_count, masks.frameCount(), complexity, set.shapes.size());
  nlohmann::json figures;
  figures["edge_distance_px"] = distanceJson(e);
  figures["keys_per_frame"] = per_frame;
  figures["complexity_with_transform"] = complexity;
  return figures;
}

int runCommand(const Options& o, bool evaluate) {
  const auto t0 = std::chrono::steady_clock::now();
  ProgressBar bar(!o.quiet && ::isatty(STDERR_FILENO));
  Progress progress;
  progress.callback = [&bar](const std::string& stage, double fraction) { bar(stage, fraction); };

  OutputPlan output_files;
  const std::vector<PlannedOutput> outputs = planOutputs(o, output_files);
  if (!evaluate && outputs.empty()) throw Error(ErrorKind::BadUsage, "run needs -o PATH or --export FORMAT=PATH");
  FrameRate fps = parseFrameRate(o.fps);
  const LoadedMatte matte = loadMatte(o, progress.sub("loading", 0.0, 0.2));
  const std::shared_ptr<const MaskSequence> masks = matte.layers.front().masks;
  if (!o.fps_typed && masks->rate_numerator > 0) fps = {masks->rate_numerator, masks->rate_denominator};
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  planFolderFiles(o, outputs, *masks, {fps, o.first_frame_number.value_or(masks->source_first_frame)}, output_files);

  PipelineParams params = o.preset == "paper" ? paperDefaults() : productDefaults(masks->width, masks->height);
  const std::vector<Parameter>& table = parameterTable();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (o.parameter_values[i]) table[i].field.set(params, *o.parameter_values[i]);
  params.untangle.path_cap = o.untangle_cap;
  const bool largest = params.shapes.mode == ShapesMode::Largest;
  if (!o.quiet) printMatteReport(matte, largest);
  ShapeSetPipeline pipeline(matte.layers);
  ShapeSetResult set_result = pipeline.run(params, progress.sub("pipeline", 0.2, 1.0));
  ShapeSet& set = set_result.set;
  set.params["threshold"] = o.threshold;
  set.fps = fps.value();
  if (o.first_frame_number) set.source_first_frame = *o.first_frame_number;
  for (AnimatedShape& shape : set.shapes) {
    shape.params["threshold"] = o.threshold;
    shape.fps = set.fps;
    shape.source_first_frame = set.source_first_frame;
  }
  // The first shape is the one --shapes largest makes: its stages are reported in full.
  const ShapeSource& primary = set_result.sources.front();
  PipelineResult& result = set_result.sources.front().result;
  result.shape = set.shapes.front();
  ExportSettings export_settings{fps, set.source_first_frame};
  export_settings.nuke_set_project = o.nuke_set_project;
  export_settings.fxs_session_start = o.fxs_session_start;
  for (const PlannedOutput& out : outputs) out.exporter->write(out.path, set, export_settings);
  if (!o.quiet) {
    printDiagnostics(set_result.report);
    std::printf("loading     %.3fs\n", load_seconds);
    printSummary(*primary.masks, result, params);
    if (params.shapes.mode == ShapesMode::All) printShapeSet(set_result);
    // eval prints it with the other figures of what an artist sees
    if (!evaluate) printVertexMotion(measureVertexMotion(result.shape, rigidMotions(*result.matches), primary.masks->first_frame));
    for (const PlannedOutput& out : outputs)
      std::printf("wrote       %s (%s)\n", out.path.c_str(), std::string(out.exporter->name).c_str());
  }
  if (!evaluate) return 0;

  const ShapeMetrics metrics = measureLayers(set, matte.layers);
  std::vector<Polygon> dense;
  std::size_t dense_max = 0, dense_total = 0;
  for (const DenseContour& c : *result.contours) {
    dense.push_back(c.vertices);
    dense_max = std::max(dense_max, c.vertices.size());
    dense_total += c.vertices.size();
  }
  const double dense_error = polygonSequenceErrorE4(dense, *primary.masks);
  const double cleaning_floor =
      [&] {
        long long differing = 0;
        for (int f = 0; f < masks->frameCount(); ++f)
          differing += static_cast<long long>(masks->raw[f].countDifferent(masks->cleaned[f]));
        return 1e4 * static_cast<double>(differing) / (static_cast<double>(masks->width) * masks->height * masks->frameCount());
      }();
  const MotionMetrics motion =
      measureMotion(result.shape, MaskBoundaries(*primary.masks), {rigidMotions(*result.matches), {}});
  const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("error       %.3f x1e-4 vs cleaned masks, %.3f vs raw masks (cleaning alone %.3f); dense contours %.3f\n",
              metrics.error_cleaned_e4, metrics.error_raw_e4, cleaning_floor, dense_error);
  std::printf("dense       %zu vertices per frame at most, %.1f on average; N / max = %.2f%s\n", dense_max,
              static_cast<double>(dense_total) / static_cast<double>(result.contours->size()),
              static_cast<double>(result.shape.vertexCount()) / static_cast<double>(std::max<std::size_t>(dense_max, 1)),
              set.shapes.size() > 1 ? " (first shape)" : "");
  std::printf("crossings   %d frames with a proper crossing\n", metrics.crossing_frames);
  if (set.shapes.size() > 1) std::printf("first shape (%s):\n", set.shapes.front().name.c_str());
  printMotionMetrics(motion);
  nlohmann::json set_figures;
  if (params.shapes.mode == ShapesMode::All) set_figures = printSetFigures(set, *masks);
  std::printf("total       %.3fs, peak memory %.1f MiB\n", total_seconds, peakMemoryMiB());

  if (!o.report_json.empty()) {
    nlohmann::json report;
    report["input"] = o.input;
    report["frames"] = masks->frameCount();
    report["first_frame"] = masks->first_frame;
    report["width"] = masks->width;
    report["height"] = masks->height;
    report["vertex_count"] = metrics.vertex_count;
    if (params.shapes.mode == ShapesMode::All) report["shapes"] = shapeSetJson(set_result);
    report["keyframe_count"] = metrics.keyframe_count;
    report["complexity"] = metrics.complexity;
    report["error_cleaned_e4"] = metrics.error_cleaned_e4;
    report["error_raw_e4"] = metrics.error_raw_e4;
    report["cleaning_floor_e4"] = cleaning_floor;
    report["dense_contour_error_e4"] = dense_error;
    report["dense_vertices_max"] = dense_max;
    report["dense_vertices_mean"] = static_cast<double>(dense_total) / static_cast<double>(result.contours->size());
    report["untangled_vertices"] = result.untangled->cycle.vertexCount();
    report["crossing_frames"] = metrics.crossing_frames;
    addMotionMetrics(motion, report);
    if (!set_figures.is_null()) report["set"] = set_figures;
    report["paths_generated"] = result.untangled->path_count;
    report["load_seconds"] = load_seconds;
    for (int s = 0; s < kStageCount; ++s) report["stage_seconds"][stageName(static_cast<Stage>(s))] = result.stage_seconds[s];
    report["total_seconds"] = total_seconds;
    report["peak_memory_mib"] = peakMemoryMiB();
    nlohmann::json per_frame = nlohmann::json::array();
    auto edge = motion.edge.frames.begin();
    for (const FrameMetrics& f : metrics.frames) {
      per_frame.push_back({{"frame", f.frame}, {"error_pixels_cleaned", f.error_pixels_cleaned},
                           {"error_pixels_raw", f.error_pixels_raw}, {"crossings", f.crossings}});
      for (; edge != motion.edge.frames.end() && edge->frame <= f.frame; ++edge)
        if (edge->frame == f.frame) per_frame.back()["edge_distance_px"] = distanceJson(edge->distance);
    }
    report["per_frame"] = std::move(per_frame);
    report["warnings"] = nlohmann::json::array();
    for (const Diagnostic& d : matteDiagnostics(matte, largest))
      if (d.severity == Severity::Warning) report["warnings"].push_back(d.message);
    writeFileAtomically(o.report_json, report.dump(1) + "\n");
    if (!o.quiet) std::printf("wrote       %s\n", o.report_json.c_str());
  }
  if (!o.overlay_dir.empty()) {
    writeOverlays(o.overlay_dir, result.shape, *primary.masks);
    if (!o.quiet) std::printf("wrote       %s/ (%d overlay PNGs)\n", o.overlay_dir.c_str(), masks->frameCount());
  }
  return 0;
}

// `tutrace params`: the parameter table as text, or as the README's option table.
int paramsCommand(bool markdown, const std::string& readme) {
  if (!readme.empty()) {
    std::ifstream in(readme, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw Error(ErrorKind::BadInput, "cannot read " + readme, readme);
    const std::string updated = withParametersMarkdown(text.str());
    if (updated != text.str()) writeFileAtomically(readme, updated);
    std::printf("%s %s\n", updated != text.str() ? "updated" : "up to date:", readme.c_str());
    return 0;
  }
  if (markdown) {
    std::printf("%s", parametersMarkdown().c_str());
    return 0;
  }
  for (const Parameter& p : parameterTable()) std::printf("%-20s %s\n", p.flag, parameterCommandLineHelp(p).c_str());
  return 0;
}

// Removes the temporary files of the writes in progress, then ends the process by the
// same signal (its exit status says so, as the default action would).
void endOnSignal(int sig) {
  removeTemporaryFilesInProgress();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

int main(int argc, char** argv) {
  // Past the file size limit (ulimit -f) a write fails with EFBIG, reported as exit 4
  // with the temporary file removed, instead of SIGXFSZ ending the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // Interrupted or terminated mid-write: no temporary file is left beside an output.
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, endOnSignal);
  const cli::ParsedCommand command = cli::parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  if (command.command == cli::Command::Exit) {
    std::cout << command.standard_output << std::flush;
    std::cerr << command.standard_error << std::flush;
    return command.exit_code;
  }
  try {
    if (command.command == cli::Command::Params) return paramsCommand(command.markdown, command.readme);
    return runCommand(command.options, command.command == cli::Command::Eval);
  } catch (const Error& e) {
    std::fprintf(stderr, "%stutrace: error: %s\n", g_progress_line_open ? "\n" : "", e.what());
    return static_cast<int>(e.kind());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%stutrace: internal error: %s\n", g_progress_line_open ? "\n" : "", e.what());
    return 70;
  }
}
