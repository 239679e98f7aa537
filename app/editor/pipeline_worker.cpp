// The worker thread: sequence loading, shape-set runs, pin remapping, metrics.
#include "editor/pipeline_worker.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "editor/edit_model.h"
#include "editor/exporters.h"
#include "tutrace/error.h"
#include "tutrace/matte_loading.h"

namespace tutrace::app {

PipelineWorker::PipelineWorker() : thread_([this] { loop(); }) {}

PipelineWorker::~PipelineWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    pending_.reset();
    cancel_ = true;
  }
  wake_worker_.notify_all();
  thread_.join();
}

void PipelineWorker::request(PipelineRequest request) {
  {
    std::lock_guard lock(mutex_);
    if (running_ && running_generation_ < request.generation) cancel_ = true;
    pending_ = std::move(request);
  }
  wake_worker_.notify_all();
}

void PipelineWorker::cancel() {
  std::lock_guard lock(mutex_);
  pending_.reset();
  if (running_) cancel_ = true;
}

std::shared_ptr<const PipelineSnapshot> PipelineWorker::takeSnapshot() {
  std::lock_guard lock(mutex_);
  return std::exchange(published_, nullptr);
}

std::shared_ptr<const SnapshotFigures> PipelineWorker::takeFigures() {
  std::lock_guard lock(mutex_);
  return std::exchange(published_figures_, nullptr);
}

std::optional<std::pair<std::uint64_t, std::string>> PipelineWorker::takeError() {
  std::lock_guard lock(mutex_);
  return std::exchange(error_, std::nullopt);
}

WorkerStatus PipelineWorker::status() const {
  std::lock_guard lock(mutex_);
  return {running_ || pending_.has_value(), stage_, fraction_, running_generation_};
}

void PipelineWorker::waitIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !running_ && !pending_; });
}

void PipelineWorker::loop() {
  for (;;) {
    PipelineRequest job;
    {
      std::unique_lock lock(mutex_);
      wake_worker_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      job = std::move(*pending_);
      pending_.reset();
      running_ = true;
      running_generation_ = job.generation;
      cancel_ = false;
      stage_ = "starting";
      fraction_ = 0.0;
    }
    try {
      measureFigures(*runJob(job));
    } catch (const Cancelled&) {
      // Superseded or cancelled: nothing more is published, the last good result stays.
    } catch (const Error& e) {
      std::lock_guard lock(mutex_);
      error_ = {{job.generation, e.what()}};
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = {{job.generation, std::string("internal error: ") + e.what()}};
    }
    {
      std::lock_guard lock(mutex_);
      running_ = false;
      stage_.clear();
    }
    idle_.notify_all();
    if (wake_) wake_();
  }
}

Progress PipelineWorker::jobProgress(std::uint64_t generation) {
  Progress progress;
  progress.cancel_flag = &cancel_;
  progress.callback = [this, generation](const std::string& stage, double fraction) {
    {
      std::lock_guard lock(mutex_);
      stage_ = stage;
      fraction_ = fraction;
    }
    if (hook_) hook_(generation, stage);  // a test holding the job sees the status it reported
    if (wake_) wake_();
  };
  return progress;
}

namespace {

bool anyPinsOrCorners(const Project& project) {
  return std::any_of(project.shapes.begin(), project.shapes.end(),
                     [](const ShapeEdits& e) {
                       return !e.pins.empty() || !e.corners.empty() || !e.deleted_points.empty() || !e.inserted_points.empty();
                     });
}

// The parameters every shape shares: the forced lists come from each shape's edits.
PipelineParams sharedParams(const Project& project) {
  PipelineParams p = project.params;
  forceEdits({}, 0, 0, p);
  return p;
}

// What the set's parts cover on each frame of `masks` (rasterizeShapeSet's rule on the
// parts' own masks), with the raw masks as they are.
std::shared_ptr<const MaskSequence> partsMatte(const MaskSequence& masks, const ShapeSetResult& run) {
  auto matte = std::make_shared<MaskSequence>(masks);
  const std::size_t count = run.sources.size();
  const auto frameOf = [&](std::size_t shape, int frame) -> const BitMask* {
    const MaskSequence& own = *run.sources[shape].masks;
    return frame >= own.first_frame && frame <= own.lastFrame()
               ? &own.cleaned[static_cast<std::size_t>(frame - own.first_frame)]
               : nullptr;
  };
  for (int i = 0; i < masks.frameCount(); ++i) {
    const int frame = masks.first_frame + i;
    BitMask covered(masks.width, masks.height);
    const int words = covered.wordsPerRow();
    for (std::size_t k = 0; k < count; ++k) {
      const BitMask* fill = run.set.shapes[k].role == ShapeRole::Fill ? frameOf(k, frame) : nullptr;
      if (!fill) continue;
      BitMask part = *fill;
      for (std::size_t h = 0; h < count; ++h) {
        const AnimatedShape& hole = run.set.shapes[h];
        const BitMask* cut = hole.role == ShapeRole::Hole && hole.parent == static_cast<int>(k) ? frameOf(h, frame) : nullptr;
        if (!cut) continue;
        for (int y = 0; y < masks.height; ++y)
          for (int w = 0; w < words; ++w) part.row(y)[w] &= ~cut->row(y)[w];
      }
      for (int y = 0; y < masks.height; ++y)
        for (int w = 0; w < words; ++w) covered.row(y)[w] |= part.row(y)[w];
    }
    matte->cleaned[static_cast<std::size_t>(i)] = std::move(covered);
  }
  return matte;
}

}  // namespace

std::shared_ptr<const PipelineSnapshot> PipelineWorker::runJob(const PipelineRequest& job) {
  const auto start = std::chrono::steady_clock::now();
  const Progress progress = jobProgress(job.generation);
  if (!masks_ || job.input != loaded_input_ || job.sequence != loaded_sequence_) {
    masks_.reset();
    pipeline_.reset();
    matte_.reset();
    matte_parts_.clear();
    boundaries_.clear();
    LoadedMatte loaded = loadMatte(job.input, job.sequence, LabelMapMode::Auto, std::nullopt, progress.sub("loading", 0, 1));
    if (progress.cancelled()) throw Cancelled{};
    masks_ = unionOfLayers(loaded);
    pipeline_ = std::make_unique<ShapeSetPipeline>(std::move(loaded.layers));
    loaded_input_ = job.input;
    loaded_sequence_ = job.sequence;
  }
  auto snapshot = std::make_shared<PipelineSnapshot>();
  snapshot->generation = job.generation;
  snapshot->input = job.input;
  snapshot->masks = masks_;
  Document doc = job.document;
  const VertexIdSpace space = idSpaceOf(doc.project.params);
  snapshot->params = sharedParams(doc.project);
  if (anyPinsOrCorners(doc.project) && !(doc.pin_space == space)) {
    // The ids belong to another untangling: run once without forced vertices to get
    // each shape's new cycle (stages 1-3 are then cached), remap, and prune again below.
    const auto bare = [&doc](int part, const MaskSequence& masks, PipelineParams& p) {
      ShapeEdits edits = doc.project.edits(part);
      edits.pins.clear();
      edits.corners.clear();
      edits.deleted_points.clear();
      edits.inserted_points.clear();
      forceEdits(edits, masks.first_frame, masks.frameCount(), p);
    };
    const ShapeSetResult probe = pipeline_->run(snapshot->params, bare, progress);
    const double radius = remapRadius(doc.project.params);
    for (const ShapeSource& source : probe.sources) {
      ShapeEdits& edits = doc.project.edits(source.part);
      edits.pins = remapPins(edits.pins, source.result, source.masks->first_frame, radius);
      edits.corners = remapCorners(edits.corners, source.result, source.masks->first_frame, radius);
      edits.deleted_points = remapDeletions(edits.deleted_points, source.result, source.masks->first_frame, radius);
      edits.inserted_points = remapInsertions(edits.inserted_points, source.result, source.masks->first_frame, radius);
    }
    snapshot->pins_remapped = true;
  }
  doc.pin_space = space;
  const auto withEdits = [&doc](int part, const MaskSequence& masks, PipelineParams& p) {
    forceEdits(doc.project.edits(part), masks.first_frame, masks.frameCount(), p);
  };
  ShapeSetResult run = pipeline_->run(snapshot->params, withEdits, progress);
  std::vector<std::shared_ptr<const MaskSequence>> parts;
  for (const ShapeSource& source : run.sources) parts.push_back(source.masks);
  if (!matte_ || parts != matte_parts_) {
    const bool largest = std::all_of(run.tracking.begin(), run.tracking.end(), [](const auto& t) { return !t; });
    matte_ = largest ? masks_ : partsMatte(*masks_, run);
    matte_parts_ = std::move(parts);
  }
  snapshot->matte = matte_;
  snapshot->set = std::move(run.set);
  snapshot->report = std::move(run.report);
  for (ShapeSource& source : run.sources) {
    if (result_hook_) result_hook_(source.result);
    SnapshotShape shape;
    shape.edits = source.part;
    shape.masks = source.masks;
    shape.result = std::move(source.result);
    shape.params = snapshot->params;
    withEdits(source.part, *source.masks, shape.params);
    shape.pins = doc.project.edits(source.part).pins;
    shape.corners = doc.project.edits(source.part).corners;
    shape.deleted_points = doc.project.edits(source.part).deleted_points;
    shape.inserted_points = doc.project.edits(source.part).inserted_points;
    for (int s = 0; s < kStageCount; ++s) {
      shape.run_count[s] = pipeline_->runCount(source.part, static_cast<Stage>(s));
      snapshot->run_count[s] += shape.run_count[s];
    }
    snapshot->shapes.push_back(std::move(shape));
  }
  snapshot->pin_space = space;
  snapshot->edited = editedShapeSet(*snapshot, doc.project);
  if (progress.cancelled()) throw Cancelled{};
  snapshot->metrics = measureShapeSet(snapshot->edited, *snapshot->matte);
  for (std::size_t i = 0; i < snapshot->shapes.size(); ++i)
    snapshot->shapes[i].metrics = measureShape(snapshot->edited.shapes[i], *snapshot->shapes[i].masks);
  snapshot->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard lock(mutex_);
  // Superseded while composing: a newer request is pending, this result is stale.
  if (cancel_) throw Cancelled{};
  // The UI also discards anything older than what it shows.
  if (!published_ || published_->generation < snapshot->generation) published_ = snapshot;
  return snapshot;
}

void PipelineWorker::measureFigures(const PipelineSnapshot& snapshot) {
  const Progress progress = jobProgress(snapshot.generation).sub("measuring", 0, 1);
  progress.report(0.0);
  if (progress.cancelled()) throw Cancelled{};
  auto figures = std::make_shared<SnapshotFigures>();
  figures->generation = snapshot.generation;
  const std::size_t count = snapshot.shapes.size();
  boundaries_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const SnapshotShape& shape = snapshot.shapes[i];
    auto& [masks, boundaries] = boundaries_[i];
    if (masks != shape.masks) {
      masks = shape.masks;
      boundaries = std::make_unique<const MaskBoundaries>(*masks);
    }
    const Progress part = progress.sub("measuring", static_cast<double>(i) / count, static_cast<double>(i + 1) / count);
    figures->motion.push_back(
        measureMotion(snapshot.edited.shapes[i], *boundaries, {rigidMotions(*shape.result.matches), {}}, part));
  }
  std::lock_guard lock(mutex_);
  if (cancel_) throw Cancelled{};
  if (!published_figures_ || published_figures_->generation < figures->generation) published_figures_ = std::move(figures);
}

}  // namespace tutrace::app
