#include "tutrace/pipeline.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>

#include "curve/control_hulls.h"
#include "support/parallel.h"
#include "tutrace/error.h"
#include "tutrace/parameters.h"

namespace tutrace {

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Contour: return "dense contour";
    case Stage::Match: return "matching";
    case Stage::Untangle: return "untangling";
    case Stage::PruneSpatial: return "spatial pruning";
    case Stage::Track: return "tracking";
    case Stage::Curve: return "curves";
    case Stage::PruneTemporal: return "temporal pruning";
  }
  return "?";
}

namespace {

// Whether stage `stage`'s own parameters are equal (its result also depends on every
// upstream stage's). Spatial pruning includes the re-placement of the kept vertices.
bool sameStageParams(Stage stage, const PipelineParams& a, const PipelineParams& b) {
  switch (stage) {
    case Stage::Contour: return a.shapes == b.shapes && a.contour == b.contour;  // the parts change with shapes
    case Stage::Match: return a.match == b.match;
    case Stage::Untangle: return a.untangle == b.untangle;
    case Stage::PruneSpatial: return a.spatial == b.spatial && a.refit == b.refit;
    case Stage::Track: return a.track == b.track;
    case Stage::Curve: return a.curve == b.curve;
    case Stage::PruneTemporal: return a.temporal == b.temporal;
  }
  return false;
}

// The traced boundary of every frame, which re-placement and temporal pruning measure
// against, indexed once (see FrameBoundaries) in place (the index keeps the contours
// alive) and kept with the contours in the cache.
std::shared_ptr<const FrameBoundaries> indexBoundaries(const std::shared_ptr<const std::vector<DenseContour>>& contours,
                                                       const FrameBoundaries::ForEachFrame& for_each = {}) {
  std::vector<const Polygon*> boundaries;
  boundaries.reserve(contours->size());
  for (const DenseContour& c : *contours) boundaries.push_back(&c.boundary);
  return std::make_shared<const FrameBoundaries>(contours, std::move(boundaries), for_each);
}

const FrameBoundaries& frameBoundaries(PipelineResult& out) {
  if (!out.boundaries) out.boundaries = indexBoundaries(out.contours);
  return *out.boundaries;
}

bool tracking(const PipelineParams& params) {
  return params.track.follow_material || params.track.transform != TransformKind::None;
}

bool needsBoundaries(const PipelineParams& params) {
  return params.refit.enabled || params.temporal.error == TemporalError::Boundary || tracking(params) ||
         params.curve.kind == CurveKind::Bezier;
}

// A vertex forced into the spatial circuit (an artist's pin) is forced to be an anchor
// too, so that it stays a point of the shape: `forced` holds animated-vertex ids, the
// curve stage takes positions in the kept circuit.
CurveParams withForcedAnchors(CurveParams curve, const std::vector<int>& forced, const std::vector<int>& kept) {
  for (int v : forced) {
    const auto it = std::find(kept.begin(), kept.end(), v);
    if (it != kept.end()) curve.forced_anchors.push_back(static_cast<int>(it - kept.begin()));
  }
  return curve;
}

}  // namespace

Pipeline::Pipeline(std::shared_ptr<const MaskSequence> masks) : masks_(std::move(masks)) {}

AnimatedShape buildShape(const MaskSequence& masks, const PipelineResult& result, const PipelineParams& params) {
  AnimatedShape shape;
  shape.width = masks.width;
  shape.height = masks.height;
  shape.source_first_frame = masks.source_first_frame;
  shape.first_frame = masks.first_frame;
  shape.last_frame = masks.lastFrame();
  if (result.fitted_keys) {
    const FittedKeyResult& keys = *result.fitted_keys;
    for (std::size_t k = 0; k < keys.keyframes.size(); ++k) {
      const int frame = masks.first_frame + keys.keyframes[k];
      if (!result.curves) {
        shape.keyframes.push_back({frame, keys.key_points[k]});
        continue;
      }
      CurveFrame curve = curveFromControls(keys.key_points[k]);
      shape.keyframes.push_back({frame, std::move(curve.points), std::move(curve.in), std::move(curve.out)});
    }
    if (result.curves) {
      shape.curve = CurveKind::Bezier;
      shape.corner = result.curves->corner;
    }
    if (result.tracked) {
      shape.transform = result.tracked->transform;
      for (TransformKey& key : shape.transform.keyframes) key.frame += masks.first_frame;
    }
  } else {
    const AnimatedPolygon& polygon = result.fitted->polygon;
    for (int f : result.temporal->keyframes) shape.keyframes.push_back({masks.first_frame + f, polygon.frame(f)});
  }
  for (const Parameter& p : parameterTable())
    if (p.type == ParameterType::Real || p.type == ParameterType::Integer) shape.params[p.key] = p.field.get(params);
  return shape;
}

PipelineResult Pipeline::run(const PipelineParams& params, const Progress& progress) {
  const MaskSequence& masks = *masks_;
  const int frames = masks.frameCount();
  if (frames == 0) throw Error(ErrorKind::BadInput, "the sequence has no frame to trace");
  PipelineResult out = cached_;
  bool fresh[kStageCount];
  for (int s = 0; s < kStageCount; ++s)
    fresh[s] = !have_[s] || !sameStageParams(static_cast<Stage>(s), params, cached_params_);
  // Progress ranges by typical cost.
  const double range[kStageCount + 1] = {0.0, 0.3, 0.45, 0.72, 0.82, 0.88, 0.93, 1.0};
  bool upstream_changed = false;
  for (int s = 0; s < kStageCount; ++s) {
    upstream_changed = upstream_changed || fresh[s];
    out.stage_cached[s] = !upstream_changed;
    out.stage_seconds[s] = 0.0;
    if (!upstream_changed) continue;
    // This stage and all after it are invalid from here on.
    for (int t = s; t < kStageCount; ++t) have_[t] = false;
    const Stage stage = static_cast<Stage>(s);
    Progress sub = progress.sub(stageName(stage), range[s], range[s + 1]);
    sub.report(0.0);
    const auto start = std::chrono::steady_clock::now();
    switch (stage) {
      case Stage::Contour: {
        auto contours = std::make_shared<std::vector<DenseContour>>(frames);
        detail::CountedProgress counted(sub, frames);
        detail::parallelFor(frames, [&](int f) {
          if (sub.cancelled()) throw Cancelled{};
          (*contours)[f] = extractDenseContour(masks.cleaned[f], params.contour);
          // loadMaskSequence trims or holds empty frames; a sequence built otherwise may not.
          if ((*contours)[f].vertices.size() < 3)
            throw Error(ErrorKind::BadInput,
                        "frame " + std::to_string(masks.first_frame + f) + " has no foreground to trace" +
                            (f < static_cast<int>(masks.paths.size()) ? " (" + masks.paths[f] + ")" : ""),
                        f < static_cast<int>(masks.paths.size()) ? masks.paths[f] : "", masks.first_frame + f);
          counted.itemDone();
        });
        out.contours = std::move(contours);
        out.boundaries.reset();
        break;
      }
      case Stage::Match: {
        // Each contour is matched with both neighbours: its index and normals are built once.
        std::vector<std::optional<PreparedContour>> prepared(frames);
        detail::parallelFor(frames, [&](int f) { prepared[f].emplace((*out.contours)[f].vertices); });
        auto matches = std::make_shared<std::vector<FrameMatch>>(frames - 1);
        detail::CountedProgress counted(sub, frames - 1);
        detail::parallelFor(frames - 1, [&](int f) {
          if (sub.cancelled()) throw Cancelled{};
          (*matches)[f] = matchContours(*prepared[f], *prepared[f + 1], params.match);
          counted.itemDone();
        });
        out.matches = std::move(matches);
        break;
      }
      case Stage::Untangle: {
        // Untangling carries the cycle frame by frame on one thread (the loop's first
        // item, always this thread's): the boundary index the later stages need (it
        // depends only on the contours) is built meanwhile by a pool worker, as the
        // second item, and this thread helps finish it once untangling is done (with no
        // worker free, it builds it afterwards). Should untangling throw, the index is
        // abandoned: the worker stops after its frame.
        const bool index_now = !out.boundaries && needsBoundaries(params);
        detail::SharedLoop index_frames;
        std::shared_ptr<const FrameBoundaries> index;
        detail::parallelFor(index_now ? 2 : 1, [&](int item) {
          if (item == 1) {
            index = indexBoundaries(out.contours, [&](int count, const std::function<void(int)>& body) {
              index_frames.run(count, body);
            });
            return;
          }
          try {
            std::vector<Polygon> cycles(frames);
            for (int f = 0; f < frames; ++f) cycles[f] = (*out.contours)[f].vertices;
            auto complex = std::make_shared<TutraceComplex>(buildComplex(std::move(cycles), *out.matches));
            out.untangled = std::make_shared<UntangleResult>(untangle(*complex, params.untangle, sub));
            out.complex = std::move(complex);
          } catch (...) {
            index_frames.stop();
            throw;
          }
          index_frames.help();
        });
        if (index_now) out.boundaries = std::move(index);
        break;
      }
      case Stage::PruneSpatial: {
        const AnimatedPolygon positions = cyclePositions(out.untangled->cycle, *out.complex);
        out.spatial = std::make_shared<SpatialPruneResult>(pruneSpatial(positions, params.spatial, sub));
        break;
      }
      case Stage::Track: {
        // Re-placement runs here, on the carried vertices or (tracking off) on the
        // spatially pruned ones, so switching tracking re-runs it either way.
        out.tracked.reset();
        out.fitted.reset();
        if (tracking(params))
          out.tracked = std::make_shared<TrackResult>(
              trackShape(out.spatial->polygon, *out.matches, frameBoundaries(out), params.track, params.refit, sub));
        else
          out.fitted = std::make_shared<RefitResult>(
              params.refit.enabled ? refitToBoundary(out.spatial->polygon, frameBoundaries(out), params.refit, sub)
                                   : RefitResult{out.spatial->polygon, 0});
        break;
      }
      case Stage::Curve: {
        out.curves.reset();
        if (params.curve.kind != CurveKind::Bezier) break;
        const CurveParams curve = withForcedAnchors(params.curve, params.spatial.forced, out.spatial->kept);
        if (out.tracked)
          out.curves = std::make_shared<CurveResult>(fitCurves(out.tracked->image, out.tracked->local,
                                                               out.tracked->frame_transform, out.tracked->transform.center,
                                                               frameBoundaries(out), curve, sub));
        else
          out.curves = std::make_shared<CurveResult>(
              fitCurves(out.fitted->polygon, out.fitted->polygon, {}, {}, frameBoundaries(out), curve, sub));
        break;
      }
      case Stage::PruneTemporal: {
        out.temporal.reset();
        out.fitted_keys.reset();
        if (out.curves) {
          FittedKeyResult keys = pruneTemporalCurve(*out.curves, out.tracked ? out.tracked->transform : TransformTrack{},
                                                    frameBoundaries(out), params.temporal, sub);
          detail::separateControlHulls(keys, frames);
          out.fitted_keys = std::make_shared<FittedKeyResult>(std::move(keys));
        } else if (out.tracked) {
          out.fitted_keys = std::make_shared<FittedKeyResult>(
              pruneTemporalFitted(*out.tracked, frameBoundaries(out), params.temporal, sub));
        } else {
          const bool boundary_error = params.temporal.error == TemporalError::Boundary;
          out.temporal = std::make_shared<TemporalPruneResult>(pruneTemporal(
              out.fitted->polygon, boundary_error ? &frameBoundaries(out) : nullptr, params.temporal, sub));
        }
        break;
      }
    }
    out.stage_seconds[s] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++run_count_[s];
    // Commit this stage to the cache only once it has fully succeeded.
    cached_ = out;
    switch (stage) {
      case Stage::Contour:
        cached_params_.shapes = params.shapes;
        cached_params_.contour = params.contour;
        break;
      case Stage::Match: cached_params_.match = params.match; break;
      case Stage::Untangle: cached_params_.untangle = params.untangle; break;
      case Stage::PruneSpatial:
        cached_params_.spatial = params.spatial;
        cached_params_.refit = params.refit;
        break;
      case Stage::Track: cached_params_.track = params.track; break;
      case Stage::Curve: cached_params_.curve = params.curve; break;
      case Stage::PruneTemporal: cached_params_.temporal = params.temporal; break;
    }
    have_[s] = true;
  }
  out.shape = buildShape(masks, out, params);
  cached_.shape = out.shape;
  progress.sub("done", 1.0, 1.0).report(1.0);
  return out;
}

}  // namespace tutrace
