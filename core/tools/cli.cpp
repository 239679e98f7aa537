// The `tutrace` command line: batch runs and evaluation of the core pipeline.
// It is also the proof that core/ stands alone (no GL, no UI).
//
// Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 pipeline limit (untangling cap),
// 4 output could not be written or was refused.
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tutrace/atomic_file.h"
#include "tutrace/metrics.h"
#include "tutrace/pipeline.h"
#include "tutrace/shape_json.h"

namespace {

using namespace tutrace;

struct Options {
  std::string input;
  std::string output;
  std::string frames;
  std::string channel = "auto";
  std::string on_gap = "stop";
  std::string on_empty = "stop";
  std::string temporal_error = "boundary";
  std::string untangle_method = "sequential";
  double threshold = 0.5;
  long long untangle_cap = 0;
  long long max_frame_pixels = SequenceParams{}.max_frame_pixels;
  std::string report_json;
  std::string overlay_dir;
  bool quiet = false;
  PipelineParams params;
};

void addPipelineOptions(CLI::App& app, Options& o) {
  app.add_option("INPUT", o.input, "Mask sequence: a folder of images or a printf pattern (shot.%04d.png)")->required();
  app.add_option("--d-max", o.params.contour.d_max,
                 "Dense contour: no edge longer than this (px; paper 4.2 d_max)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--err-max", o.params.contour.err_max,
                 "Dense contour: no collapse whose new edge strays farther than this from the traced boundary (px; paper err_max)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--n-iter", o.params.match.n_iter, "Matching: ICP iterations (paper 5 n_iter)")
      ->capture_default_str()->check(CLI::Range(1, 10000));
  app.add_flag("--similarity", o.params.match.similarity, "Matching: let ICP also fit a uniform scale");
  app.add_option("--l-max", o.params.spatial.l_max,
                 "Spatial pruning: most original edges one shortcut may replace (count; paper 7.1 l_max)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--w-base", o.params.spatial.w_base,
                 "Spatial pruning: weight of each kept edge, traded against the shortcut's error in px (paper w_base)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--theta-kf", o.params.temporal.theta_kf,
                 "Temporal pruning: RDP threshold over keyframes (px; paper 7.2 theta_kf)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--temporal-error", o.temporal_error,
                 "Temporal pruning deviation: boundary (distance of each interpolated vertex to that frame's traced "
                 "boundary), position (to the vertex's own position), paper (perpendicular distance in R^2N)")
      ->capture_default_str()->check(CLI::IsMember({"boundary", "position", "paper"}));
  app.add_option("--frames", o.frames, "Inclusive frame range A:B (frame = file number - first file number)");
  app.add_option("--channel", o.channel,
                 "Binarization channel: auto (alpha if any frame has a non-opaque alpha, else any), alpha, luma, any (max of R,G,B)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "alpha", "luma", "any"}));
  app.add_option("--threshold", o.threshold, "Binarization threshold, fraction of full scale")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--on-gap", o.on_gap, "A missing frame number: stop (error) or hold the previous frame")
      ->capture_default_str()->check(CLI::IsMember({"stop", "hold"}));
  app.add_option("--on-empty", o.on_empty, "An all-background frame mid-shot: stop (error) or hold the previous frame")
      ->capture_default_str()->check(CLI::IsMember({"stop", "hold"}));
  app.add_option("--untangle", o.untangle_method,
                 "Untangling method: sequential (linear in frames, default) or paper (path enumeration, §6; "
                 "exponential in frames, refused past --untangle-cap)")
      ->capture_default_str()->check(CLI::IsMember({"sequential", "paper"}));
  app.add_option("--untangle-cap", o.untangle_cap,
                 "Most animated vertices the paper untangler may generate (count; 0 = sized for about 512 MiB)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--max-frame-pixels", o.max_frame_pixels,
                 "Largest frame accepted (width x height, pixels); a larger frame is refused before it is decoded")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_flag("-q,--quiet", o.quiet, "No progress bar and no summary");
}

SequenceParams sequenceParams(const Options& o) {
  SequenceParams p;
  p.channel = o.channel == "alpha" ? ChannelMode::Alpha
              : o.channel == "luma" ? ChannelMode::Luma
              : o.channel == "any"  ? ChannelMode::Any
                                    : ChannelMode::Auto;
  p.threshold = o.threshold;
  p.on_gap = o.on_gap == "hold" ? GapPolicy::Hold : GapPolicy::Stop;
  p.on_empty = o.on_empty == "hold" ? EmptyPolicy::Hold : EmptyPolicy::Stop;
  p.max_frame_pixels = o.max_frame_pixels;
  if (!o.frames.empty()) {
    const auto colon = o.frames.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      std::size_t used_a = 0, used_b = 0;
      const std::string a = o.frames.substr(0, colon), b = o.frames.substr(colon + 1);
      FrameRange range{std::stoi(a, &used_a), std::stoi(b, &used_b)};
      if (used_a != a.size() || used_b != b.size() || range.last < range.first) throw std::invalid_argument("order");
      p.frames = range;
    } catch (const std::exception&) {
      throw Error(ErrorKind::BadUsage, "--frames expects A:B with A <= B, e.g. 0:9 (got \"" + o.frames + "\")");
    }
  }
  return p;
}

// An output that is one of the input frames would destroy the user's data: refuse it
// (compared by device and inode, so other spellings of the same path are caught).
void refuseOutputOverInput(const std::string& output, const MaskSequence& masks) {
  struct stat out_stat {};
  if (::stat(output.c_str(), &out_stat) != 0) return;
  for (std::size_t i = 0; i < masks.paths.size(); ++i) {
    struct stat in_stat {};
    if (::stat(masks.paths[i].c_str(), &in_stat) == 0 && in_stat.st_dev == out_stat.st_dev &&
        in_stat.st_ino == out_stat.st_ino)
      throw Error(ErrorKind::OutputFailed,
                  "refusing to write " + output + ": it is input frame " + std::to_string(masks.first_frame + i) +
                      " (" + masks.paths[i] + ")", output, masks.first_frame + static_cast<int>(i));
  }
}

void checkOutputFolder(const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(output).has_parent_path() ? fs::path(output).parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw Error(ErrorKind::OutputFailed, "cannot write " + output + ": " + parent.string() + " is not a folder", output);
  if (fs::is_directory(output, ec))
    throw Error(ErrorKind::OutputFailed, "cannot write " + output + ": it is a folder", output);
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

void printReport(const MaskSequence& masks) {
  for (const Diagnostic& d : masks.report) {
    const char* tag = d.severity == Severity::Warning ? "warning" : d.severity == Severity::Error ? "error" : "note";
    std::fprintf(stderr, "%s: %s\n", tag, d.message.c_str());
  }
}

void printSummary(const MaskSequence& masks, const PipelineResult& r) {
  std::printf("frames      %d (%d..%d, source first frame %lld), %dx%d, channel %s\n", masks.frameCount(),
              masks.first_frame, masks.lastFrame(), masks.source_first_frame, masks.width, masks.height,
              channelModeName(masks.channel_used));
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
  std::printf("slide       %.2f px/frame mean tangential motion of the vertices after rigid motion\n", r.mean_slide_px);
  if (!r.temporal->added_for_crossing.empty())
    std::printf("keys        %zu keyframes added to avoid crossings in between\n", r.temporal->added_for_crossing.size());
  std::printf("time       ");
  for (int s = 0; s < kStageCount; ++s) std::printf(" %s %.3fs%s", stageName(static_cast<Stage>(s)), r.stage_seconds[s], s + 1 < kStageCount ? "," : "\n");
}

int runCommand(const Options& o, bool evaluate) {
  const auto t0 = std::chrono::steady_clock::now();
  ProgressBar bar(!o.quiet && ::isatty(STDERR_FILENO));
  Progress progress;
  progress.callback = [&bar](const std::string& stage, double fraction) { bar(stage, fraction); };

  if (!o.output.empty()) checkOutputFolder(o.output);
  auto masks = std::make_shared<MaskSequence>(loadMaskSequence(o.input, sequenceParams(o), progress.sub("loading", 0.0, 0.2)));
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet) printReport(*masks);
  if (!o.output.empty()) refuseOutputOverInput(o.output, *masks);

  PipelineParams params = o.params;
  params.untangle.path_cap = o.untangle_cap;
  params.untangle.method = o.untangle_method == "paper" ? UntangleMethod::Paper : UntangleMethod::Sequential;
  params.temporal.error = o.temporal_error == "position" ? TemporalError::Position
                          : o.temporal_error == "paper"  ? TemporalError::PaperR2N
                                                         : TemporalError::Boundary;
  Pipeline pipeline(masks);
  PipelineResult result = pipeline.run(params, progress.sub("pipeline", 0.2, 1.0));
  result.shape.params["threshold"] = o.threshold;

  if (!o.output.empty()) saveShape(o.output, result.shape);
  if (!o.quiet) {
    std::printf("loading     %.3fs\n", load_seconds);
    printSummary(*masks, result);
    if (!o.output.empty()) std::printf("wrote       %s\n", o.output.c_str());
  }
  if (!evaluate) return 0;

  const ShapeMetrics metrics = measureShape(result.shape, *masks);
  std::vector<Polygon> dense;
  for (const DenseContour& c : *result.contours) dense.push_back(c.vertices);
  const double dense_error = polygonSequenceErrorE4(dense, *masks);
  const double cleaning_floor =
      [&] {
        long long differing = 0;
        for (int f = 0; f < masks->frameCount(); ++f)
          differing += static_cast<long long>(masks->raw[f].countDifferent(masks->cleaned[f]));
        return 1e4 * static_cast<double>(differing) / (static_cast<double>(masks->width) * masks->height * masks->frameCount());
      }();
  const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("error       %.3f x1e-4 vs cleaned masks, %.3f vs raw masks (cleaning alone %.3f); dense contours %.3f\n",
              metrics.error_cleaned_e4, metrics.error_raw_e4, cleaning_floor, dense_error);
  std::printf("crossings   %d frames with a proper crossing\n", metrics.crossing_frames);
  std::printf("total       %.3fs, peak memory %.1f MiB\n", total_seconds, peakMemoryMiB());

  if (!o.report_json.empty()) {
    nlohmann::json report;
    report["input"] = o.input;
    report["frames"] = masks->frameCount();
    report["first_frame"] = masks->first_frame;
    report["width"] = masks->width;
    report["height"] = masks->height;
    report["vertex_count"] = metrics.vertex_count;
    report["keyframe_count"] = metrics.keyframe_count;
    report["complexity"] = metrics.complexity;
    report["error_cleaned_e4"] = metrics.error_cleaned_e4;
    report["error_raw_e4"] = metrics.error_raw_e4;
    report["cleaning_floor_e4"] = cleaning_floor;
    report["dense_contour_error_e4"] = dense_error;
    report["crossing_frames"] = metrics.crossing_frames;
    report["mean_slide_px"] = result.mean_slide_px;
    report["paths_generated"] = result.untangled->path_count;
    report["load_seconds"] = load_seconds;
    for (int s = 0; s < kStageCount; ++s) report["stage_seconds"][stageName(static_cast<Stage>(s))] = result.stage_seconds[s];
    report["total_seconds"] = total_seconds;
    report["peak_memory_mib"] = peakMemoryMiB();
    nlohmann::json per_frame = nlohmann::json::array();
    for (const FrameMetrics& f : metrics.frames)
      per_frame.push_back({{"frame", f.frame}, {"error_pixels_cleaned", f.error_pixels_cleaned},
                           {"error_pixels_raw", f.error_pixels_raw}, {"crossings", f.crossings}});
    report["per_frame"] = std::move(per_frame);
    report["warnings"] = nlohmann::json::array();
    for (const Diagnostic& d : masks->report)
      if (d.severity == Severity::Warning) report["warnings"].push_back(d.message);
    writeFileAtomically(o.report_json, report.dump(1) + "\n");
    if (!o.quiet) std::printf("wrote       %s\n", o.report_json.c_str());
  }
  if (!o.overlay_dir.empty()) {
    writeOverlays(o.overlay_dir, result.shape, *masks);
    if (!o.quiet) std::printf("wrote       %s/ (%d overlay PNGs)\n", o.overlay_dir.c_str(), masks->frameCount());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // `tutrace INPUT ...` is `tutrace run INPUT ...`.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] != "run" && args[0] != "eval" && args[0] != "--help" && args[0] != "-h" &&
      args[0] != "--version")
    args.insert(args.begin(), "run");

  CLI::App app{"Tutrace: binary mask sequence -> one editable animated shape (N points keyed at K keyframes)."};
  app.set_version_flag("--version", "tutrace 0.1.0");
  app.require_subcommand(1);
  Options run_options, eval_options;
  CLI::App* run = app.add_subcommand("run", "Trace a mask sequence and write the shape JSON");
  addPipelineOptions(*run, run_options);
  run->add_option("-o,--output", run_options.output, "Shape JSON to write (atomic)")->required();
  CLI::App* eval = app.add_subcommand("eval", "Run the pipeline and print metrics (error x1e4, N, K, crossings, time, memory)");
  addPipelineOptions(*eval, eval_options);
  eval->add_option("-o,--output", eval_options.output, "Also write the shape JSON");
  eval->add_option("--json", eval_options.report_json, "Write the metrics report as JSON");
  eval->add_option("--overlay", eval_options.overlay_dir, "Write one overlay PNG per frame into this folder");

  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector of arguments
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ErrorKind::BadUsage);
  }
  try {
    return run->parsed() ? runCommand(run_options, false) : runCommand(eval_options, true);
  } catch (const Error& e) {
    std::fprintf(stderr, "%stutrace: error: %s\n", g_progress_line_open ? "\n" : "", e.what());
    return static_cast<int>(e.kind());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%stutrace: internal error: %s\n", g_progress_line_open ? "\n" : "", e.what());
    return 70;
  }
}
