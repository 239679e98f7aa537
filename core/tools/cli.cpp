// The `tutrace` command line: batch runs and evaluation of the core pipeline.
// It is also the proof that core/ stands alone (no GL, no UI).
//
// Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 pipeline limit (untangling cap),
// 4 output could not be written or was refused; `tutrace batch` 5 when a shot failed.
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

#include "cli_batch.h"
#include "cli_options.h"
#include "cli_run.h"
#include "eval_report.h"
#include "run_steps.h"
#include "tutrace/atomic_file.h"
#include "tutrace/export.h"
#include "tutrace/metrics.h"
#include "tutrace/motion_metrics.h"
#include "tutrace/output_plan.h"
#include "tutrace/parameters.h"
#include "tutrace/pipeline.h"
#include "tutrace/shape_json.h"
#include "tutrace/shape_set_pipeline.h"

namespace {

using namespace tutrace;

using cli::Evaluation;
using cli::LayerError;
using cli::Options;
using cli::SetFigures;
using cli::evaluationReport;
using cli::loadMatte;
using cli::pipelineParams;
using cli::stampPlate;

struct PlannedOutput {
  const Exporter* exporter = nullptr;
  std::string path;
};

// Every output of the command line, formats resolved.
std::vector<PlannedOutput> resolveOutputs(const Options& o) {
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
  return plan;
}

// The outputs checked before any work is done (output_plan.h), the input frames
// protected. A folder output's files are added once the frames are known
// (planFolderFiles).
std::vector<PlannedOutput> planOutputs(const Options& o, OutputPlan& files) {
  std::vector<PlannedOutput> plan = resolveOutputs(o);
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
  std::printf("keys        K/F %.2f (%d of %d frames), transform keys %d, N x K + 4 T = %lld, %lld stacked points "
              "(< %.1f px from the next)\n", m.keys.keys_per_frame, m.keys.point_keys, m.keys.frames, m.keys.transform_keys,
              m.keys.complexity, m.keys.stacked_points, kStackedPointPx);
  printVertexMotion(m.motion);
  std::printf("jumps       %lld vertex moves past 2 p99 + 3 px of the boundary's own motion, in %zu frame pairs; "
              "largest %.2f of that\n", m.jumps.count, m.jumps.frames.size(), m.jumps.worst_ratio);
  std::printf("half frames %zu of %d cross, %zu stray past 1 px + half the boundaries' motion (worst by %.2f px)\n",
              m.half_frames.crossing_frames.size(), m.half_frames.measured, m.half_frames.astray_frames.size(),
              m.half_frames.worst_excess_px);
}

void printDiagnostics(const std::vector<Diagnostic>& report) {
  for (const Diagnostic& d : report) {
    const char* tag = d.severity == Severity::Warning ? "warning" : d.severity == Severity::Error ? "error" : "note";
    std::fprintf(stderr, "%s: %s\n", tag, d.message.c_str());
  }
}

void printMatteReport(const LoadedMatte& matte, bool largest) { printDiagnostics(matteDiagnostics(matte, largest)); }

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

// What an artist sees of the whole set: its outlines against the raw masks' boundaries
// (holes and every small part included), and the keys of all shapes.
void printSetFigures(const SetFigures& figures) {
  const DistanceStats& e = figures.edge;
  std::printf("edge (all)  mean %.2f px, p95 %.2f, p99 %.2f, max %.2f (every shape's outline to the raw masks' boundaries, "
              "both ways)\n", e.mean, e.p95, e.p99, e.max);
  std::printf("keys (all)  K/F %.2f (%d of %d frames hold a key of some shape), N x K + 4 T = %lld over %zu shapes, "
              "%lld stacked points\n", figures.keys_per_frame, figures.keyframe_count, figures.frames, figures.complexity,
              figures.shape_count, figures.stacked_points);
}

}  // namespace

namespace tutrace::cli {

std::string shapeJsonOutput(const Options& o) {
  for (const PlannedOutput& out : resolveOutputs(o))
    if (std::string_view(out.exporter->name) == "json") return out.path;
  return "";
}

std::vector<std::string> outputPaths(const Options& o) {
  std::vector<std::string> paths;
  for (const PlannedOutput& out : resolveOutputs(o)) paths.push_back(out.path);
  return paths;
}

int runCommand(const Options& o, bool evaluate, const RunHooks* hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  ProgressBar bar(!o.quiet && ::isatty(STDERR_FILENO));
  Progress progress;
  progress.callback = [&bar](const std::string& stage, double fraction) { bar(stage, fraction); };
  if (hooks && hooks->progress) progress.callback = hooks->progress;

  OutputPlan output_files;
  const std::vector<PlannedOutput> outputs = planOutputs(o, output_files);
  if (!evaluate && outputs.empty()) throw Error(ErrorKind::BadUsage, "run needs -o PATH or --export FORMAT=PATH");
  FrameRate fps = parseFrameRate(o.fps);
  const LoadedMatte matte = loadMatte(o, progress.sub("loading", 0.0, 0.2));
  const std::shared_ptr<const MaskSequence> masks = matte.layers.front().masks;
  if (!o.fps_typed && masks->rate_numerator > 0) fps = {masks->rate_numerator, masks->rate_denominator};
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  planFolderFiles(o, outputs, *masks, {fps, o.first_frame_number.value_or(masks->source_first_frame)}, output_files);

  const PipelineParams params = cli::pipelineParams(o, masks->width, masks->height);
  const bool largest = params.shapes.mode == ShapesMode::Largest;
  if (!o.quiet) printMatteReport(matte, largest);
  ShapeSetPipeline pipeline(matte.layers);
  ShapeSetResult set_result = pipeline.run(params, progress.sub("pipeline", 0.2, 1.0));
  stampPlate(set_result, o, fps);
  const ShapeSet& set = set_result.set;
  const ShapeSource& primary = set_result.sources.front();
  const PipelineResult& result = primary.result;
  ExportSettings export_settings{fps, set.source_first_frame};
  export_settings.nuke_set_project = o.nuke_set_project;
  export_settings.fxs_session_start = o.fxs_session_start;
  // The hooks' shape JSON is written last: once it is there, every other output is.
  const std::string held = hooks && hooks->write_shape_json ? shapeJsonOutput(o) : "";
  for (const PlannedOutput& out : outputs)
    if (out.path != held) out.exporter->write(out.path, set, export_settings);
  if (!held.empty()) hooks->write_shape_json(held, exportShapeJson(set, export_settings));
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

  const Evaluation evaluation = cli::evaluate(set_result, matte, params);
  const ShapeMetrics& metrics = evaluation.metrics;
  const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const LayerError& layer : evaluation.layers)
    std::printf("object %-4d error %.3f x1e-4 vs its cleaned masks, %.3f vs its raw masks\n", layer.label,
                layer.error_cleaned_e4, layer.error_raw_e4);
  std::printf("error       %.3f x1e-4 vs cleaned masks, %.3f vs raw masks (cleaning alone %.3f); dense contours %.3f\n",
              metrics.error_cleaned_e4, metrics.error_raw_e4, evaluation.cleaning_floor_e4, evaluation.dense_error_e4);
  std::printf("dense       %zu vertices per frame at most, %.1f on average; N / max = %.2f%s\n", evaluation.dense_max,
              evaluation.dense_mean,
              static_cast<double>(result.shape.vertexCount()) / static_cast<double>(std::max<std::size_t>(evaluation.dense_max, 1)),
              set.shapes.size() > 1 ? " (first shape)" : "");
  std::printf("crossings   %d frames with a proper crossing\n", metrics.crossing_frames);
  if (set.shapes.size() > 1) std::printf("first shape (%s):\n", set.shapes.front().name.c_str());
  printMotionMetrics(evaluation.motion);
  if (evaluation.set) printSetFigures(*evaluation.set);
  std::printf("total       %.3fs, peak memory %.1f MiB\n", total_seconds, peakMemoryMiB());

  if (!o.report_json.empty()) {
    nlohmann::json report = evaluationReport(evaluation, set_result, matte, params);
    report["input"] = o.input;
    report["load_seconds"] = load_seconds;
    report["total_seconds"] = total_seconds;
    report["peak_memory_mib"] = peakMemoryMiB();
    writeFileAtomically(o.report_json, report.dump(1) + "\n");
    if (!o.quiet) std::printf("wrote       %s\n", o.report_json.c_str());
  }
  if (!o.overlay_dir.empty()) {
    writeOverlays(o.overlay_dir, result.shape, *primary.masks);
    if (!o.quiet) std::printf("wrote       %s/ (%d overlay PNGs)\n", o.overlay_dir.c_str(), masks->frameCount());
  }
  return 0;
}

}  // namespace tutrace::cli

namespace {

using tutrace::cli::runCommand;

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
    if (command.command == cli::Command::Batch) return cli::batchCommand(command.batch);
    return runCommand(command.options, command.command == cli::Command::Eval);
  } catch (const Error& e) {
    std::fprintf(stderr, "%stutrace: error: %s\n", g_progress_line_open ? "\n" : "", e.what());
    return static_cast<int>(e.kind());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%stutrace: internal error: %s\n", g_progress_line_open ? "\n" : "", e.what());
    return 70;
  }
}
