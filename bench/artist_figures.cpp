// What an artist sees, in tutrace-bench-compare (see artist_figures.h).
#include "artist_figures.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "baselines/process.h"
#include "synthetic_shots.h"
#include "tutrace/shape_json.h"

namespace tutrace::bench {

namespace {

namespace fs = std::filesystem;

std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

// "ours / reference (ratio x)"; no ratio when the reference's figure is 0.
std::string side(const char* fmt, double ours, double reference) {
  std::string cell = format(fmt, ours) + " / " + format(fmt, reference);
  if (reference != 0.0) cell += " (" + format("%.2f", ours / reference) + "x)";
  return cell;
}

}  // namespace

std::optional<AnimatedShape> runCli(const std::string& cli, const std::string& input, const std::string& work_dir,
                                    int repeats, MethodResult& row) {
  fs::create_directories(work_dir);
  const std::string json = (fs::path(work_dir) / "shape.json").string();
  row.cli_wall_seconds = row.cli_cpu_seconds = std::numeric_limits<double>::max();
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const baselines::TimedProcess run = baselines::runTimedProcess({cli, "run", input, "-o", json, "-q"}, false);
    if (run.result.exit_code != 0) {
      row.note = cli + " run " + input + " failed (exit " + std::to_string(run.result.exit_code) + ")";
      return std::nullopt;
    }
    row.cli_wall_seconds = std::min(row.cli_wall_seconds, run.wall_seconds);
    row.cli_cpu_seconds = std::min(row.cli_cpu_seconds, run.cpu_seconds);
  }
  return loadShape(json);
}

void addReference(SequenceResult& r, const std::string& input, const MaskSequence& masks,
                  const MaskBoundaries& boundaries, const MotionOptions& motion, const CompareOptions& options) {
  const std::string label = "reference CLI (product defaults)";
  const fs::path work = fs::path(options.work_dir) / r.name;
  MethodResult timing;
  const std::optional<AnimatedShape> shape =
      runCli(options.reference_cli, input, (work / "reference").string(), options.timing_repeats, timing);
  if (!shape) {
    r.reference.method = label;
    r.reference.note = timing.note;
    return;
  }
  r.reference = measureShapeRow(label, *shape, masks, boundaries, motion);
  r.reference.cli_wall_seconds = timing.cli_wall_seconds;
  r.reference.cli_cpu_seconds = timing.cli_cpu_seconds;
  if (!options.our_cli.empty() && runCli(options.our_cli, input, (work / "ours").string(), options.timing_repeats, timing)) {
    r.product.cli_wall_seconds = timing.cli_wall_seconds;
    r.product.cli_cpu_seconds = timing.cli_cpu_seconds;
  }
}

SequenceResult evaluateTruthShot(const synthetic::TruthShot& shot, const CompareOptions& options) {
  auto masks = std::make_shared<const MaskSequence>(shot.masks);
  SequenceResult r;
  r.name = shot.name;
  r.frames = masks->frameCount();
  r.width = masks->width;
  r.height = masks->height;
  const MaskBoundaries boundaries(*masks);
  MotionOptions motion;
  motion.truth = [&shot](int frame, Vec2 p) { return shot.flow(frame, p); };
  Pipeline pipeline(masks);
  r.product = runTutrace("Tutrace (product defaults)", pipeline, productDefaults(masks->width, masks->height), *masks,
                         boundaries, motion);
  if (!options.reference_cli.empty()) {
    const fs::path frames = fs::path(options.work_dir) / shot.name / "frames";
    synthetic::writePngSequence(*masks, frames.string());
    addReference(r, frames.string(), *masks, boundaries, motion, options);
  }
  return r;
}

std::string artistTable(const std::vector<SequenceResult>& results) {
  std::ostringstream out;
  out << "| sequence | method | edge mean (px) | edge p99 | edge max | K/F | T | N x K + 4 T | slide (px/frame) | "
         "swim (px/frame) | swim vs truth (px, % of the motion) | jumps (frame pairs) | half frames crossing / astray |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SequenceResult& r : results)
    for (const MethodResult* m : {&r.product, &r.paper, &r.reference}) {
      if (!m->ran) continue;
      const MotionMetrics& a = m->motion;
      out << "| " << r.name << " | " << m->method << " | " << format("%.2f", a.edge.shot.mean) << " | "
          << format("%.2f", a.edge.shot.p99) << " | " << format("%.2f", a.edge.shot.max) << " | "
          << format("%.2f", a.keys.keys_per_frame) << " | " << a.keys.transform_keys << " | " << a.keys.complexity << " | "
          << format("%.2f", a.motion.slide_px) << " | " << format("%.2f", a.motion.swim_px) << " | "
          << (a.has_truth ? format("%.2f", a.truth.swim_px) + " (" + format("%.0f", a.truth.percent) + " %)" : "") << " | "
          << a.jumps.count << " (" << a.jumps.frames.size() << ") | " << a.half_frames.crossing_frames.size() << " / "
          << a.half_frames.astray_frames.size() << " of " << a.half_frames.measured << " |\n";
    }
  return out.str();
}

std::string referenceTable(const std::vector<SequenceResult>& results) {
  std::ostringstream out;
  out << "| sequence | edge mean (px) | edge p99 | edge max | K/F | N x K + 4 T | slide (px/frame) | swim (px/frame) | "
         "swim vs truth (px) | jumps | half-frame failures | CLI wall (s) | CLI CPU (s) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> notes;
  for (const SequenceResult& r : results) {
    if (!r.reference.ran) {
      if (!r.reference.note.empty()) notes.push_back(r.name + ": " + r.reference.note);
      continue;
    }
    const MotionMetrics &o = r.product.motion, &f = r.reference.motion;
    out << "| " << r.name << " | " << side("%.2f", o.edge.shot.mean, f.edge.shot.mean) << " | "
        << side("%.2f", o.edge.shot.p99, f.edge.shot.p99) << " | " << side("%.2f", o.edge.shot.max, f.edge.shot.max)
        << " | " << side("%.2f", o.keys.keys_per_frame, f.keys.keys_per_frame) << " | "
        << side("%.0f", static_cast<double>(o.keys.complexity), static_cast<double>(f.keys.complexity)) << " | "
        << side("%.2f", o.motion.slide_px, f.motion.slide_px) << " | " << side("%.2f", o.motion.swim_px, f.motion.swim_px)
        << " | " << (o.has_truth ? side("%.2f", o.truth.swim_px, f.truth.swim_px) : "") << " | "
        << side("%.0f", static_cast<double>(o.jumps.count), static_cast<double>(f.jumps.count)) << " | "
        << side("%.0f", static_cast<double>(o.half_frames.failedFrames().size()),
                static_cast<double>(f.half_frames.failedFrames().size())) << " | "
        << side("%.3f", r.product.cli_wall_seconds, r.reference.cli_wall_seconds) << " | "
        << side("%.3f", r.product.cli_cpu_seconds, r.reference.cli_cpu_seconds) << " |\n";
  }
  for (const std::string& n : notes) out << "\n" << n << "\n";
  return out.str();
}

}  // namespace tutrace::bench
