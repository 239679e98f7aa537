// The pipeline never runs on the UI thread: PipelineWorker owns one thread, the
// loaded sequence and the core ShapeSetPipeline over it (a Pipeline with its per-stage
// cache for every shape of the set, each shape run with its own edits). The UI posts
// requests tagged with the document generation; the newest request wins, a running
// job older than it is cancelled, and results come back as immutable snapshots.
// A cancelled or failed job publishes no snapshot, so the last good one stays.
// A job publishes its snapshot as soon as the pipeline returns, then measures the
// artist's figures of its shape (the slow part) and publishes them apart, tagged with
// the same generation; a newer request cancels that measuring like a run.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "editor/document.h"
#include "tutrace/metrics.h"
#include "tutrace/motion_metrics.h"
#include "tutrace/pipeline.h"
#include "tutrace/shape_set_pipeline.h"

namespace tutrace::app {

struct PipelineRequest {
  std::uint64_t generation = 0;
  std::string input;
  SequenceParams sequence;
  Document document;  // params and every shape's edits (ids valid in document.pin_space)
};

// One shape of a finished run: what its own pipeline made of its part of the matte.
struct SnapshotShape {
  int edits = 0;  // the index of its edits in Project::shapes (the part that made it)
  std::shared_ptr<const MaskSequence> masks;  // its own sequence, over its lifetime
  PipelineResult result;
  PipelineParams params;            // with the forced lists of its edits actually used
  std::vector<Pin> pins;            // the request's pins of this shape, remapped when the ids changed
  std::vector<CornerEdit> corners;  // its corner edits, likewise
  std::vector<PointDeletion> deleted_points;  // its deleted points, likewise
  std::vector<PointInsertion> inserted_points;  // its inserted points, likewise
  ShapeMetrics metrics;             // of its edited shape against `masks`
  int run_count[kStageCount] = {};  // its pipeline's runCount after this run
};

// One finished run. Everything is immutable once published.
struct PipelineSnapshot {
  std::uint64_t generation = 0;
  std::string input;
  std::shared_ptr<const MaskSequence> masks;  // the whole matte as loaded (the plate's range)
  // The same as the set traces it: as `cleaned`, what the parts cover on each frame (each
  // fill's mask without its holes', united); `masks` itself with --shapes largest.
  std::shared_ptr<const MaskSequence> matte;
  ShapeSet set;                       // the pipeline's set: plate, names, roles, parents, colours
  std::vector<SnapshotShape> shapes;  // [shape] as set.shapes
  std::vector<Diagnostic> report;     // parts of the matte left out, parts that failed
  PipelineParams params;       // every shape's, before its own forced lists
  bool pins_remapped = false;  // pins and corners differ from the request's (adopt them)
  VertexIdSpace pin_space;
  ShapeSet edited;             // the set with the request's edits (editedShapeSet)
  ShapeMetrics metrics;        // of `edited` against `matte`
  int run_count[kStageCount] = {};  // the shapes' run counts summed
  double seconds = 0.0;        // wall time of the run
};

// The artist's figures of one snapshot's shapes, measured after it is published.
struct SnapshotFigures {
  std::uint64_t generation = 0;    // of the snapshot measured
  std::vector<MotionMetrics> motion;  // [shape]: edge distance, keys, slide, swim, jumps, half frames
};

struct WorkerStatus {
  bool busy = false;
  std::string stage;
  double fraction = 0.0;
  std::uint64_t generation = 0;  // of the job running (busy) or last finished
};

class PipelineWorker {
 public:
  PipelineWorker();
  ~PipelineWorker();
  PipelineWorker(const PipelineWorker&) = delete;
  PipelineWorker& operator=(const PipelineWorker&) = delete;

  // Replaces any pending request; cancels the running job if it is older.
  void request(PipelineRequest request);
  // Cancels the running job and drops the pending one; the last result stays.
  void cancel();
  // The newest snapshot published since the last call, if any.
  std::shared_ptr<const PipelineSnapshot> takeSnapshot();
  // The newest figures published since the last call, if any. Published after their
  // snapshot: take the snapshot first, then figures for its generation.
  std::shared_ptr<const SnapshotFigures> takeFigures();
  // The newest failure since the last call ("" = none): message and its generation.
  std::optional<std::pair<std::uint64_t, std::string>> takeError();
  WorkerStatus status() const;
  // Blocks until no job is pending or running (tests and headless mode only).
  void waitIdle();
  // Called on the worker thread whenever a job progresses or ends (e.g. to wake
  // the UI's event loop). Set before the first request.
  void setWakeCallback(std::function<void()> wake) { wake_ = std::move(wake); }
  // Test hook: called on the worker thread with (generation, stage) at every
  // progress report, so a test can hold a job at a known point. Set before use.
  void setProgressHook(std::function<void(std::uint64_t, const std::string&)> hook) { hook_ = std::move(hook); }
  // Test hook: called on the worker thread with every shape's result of a run before
  // the edits are composed onto it (e.g. to stand in a Bezier shape for the pipeline's).
  // Set before use.
  void setResultHook(std::function<void(PipelineResult&)> hook) { result_hook_ = std::move(hook); }

 private:
  void loop();
  // Both publish their result, and throw Cancelled when superseded or cancelled.
  std::shared_ptr<const PipelineSnapshot> runJob(const PipelineRequest& request);
  void measureFigures(const PipelineSnapshot& snapshot);
  Progress jobProgress(std::uint64_t generation);

  mutable std::mutex mutex_;
  std::condition_variable wake_worker_;
  std::condition_variable idle_;
  std::optional<PipelineRequest> pending_;
  bool running_ = false;
  bool quit_ = false;
  std::uint64_t running_generation_ = 0;
  std::atomic<bool> cancel_{false};
  std::shared_ptr<const PipelineSnapshot> published_;
  std::shared_ptr<const SnapshotFigures> published_figures_;
  std::optional<std::pair<std::uint64_t, std::string>> error_;
  std::string stage_;
  double fraction_ = 0.0;
  std::function<void()> wake_;
  std::function<void(std::uint64_t, const std::string&)> hook_;
  std::function<void(PipelineResult&)> result_hook_;

  // Worker-thread state: the sequence loaded and the pipeline over it.
  std::string loaded_input_;
  SequenceParams loaded_sequence_;
  std::shared_ptr<const MaskSequence> masks_;
  std::unique_ptr<ShapeSetPipeline> pipeline_;
  std::shared_ptr<const MaskSequence> matte_;                   // of the last run's parts,
  std::vector<std::shared_ptr<const MaskSequence>> matte_parts_;  // made of these
  // Each shape's sequence and its boundaries, built on the first figures of it.
  std::vector<std::pair<std::shared_ptr<const MaskSequence>, std::unique_ptr<const MaskBoundaries>>> boundaries_;

  std::thread thread_;  // last: starts after every member is constructed
};

}  // namespace tutrace::app
