// Private to temporal pruning: keys fitted, not copied. Given which frames are keys,
// each vertex's key positions (in the shape's own coordinates) are the least-squares
// fit of its whole trajectory: every frame's linear in-between, mapped by that frame's
// transform, against the frame's tracked image position, with the error across the
// outline (along the normal) weighted fully and the slide along it by
// `kTangentialWeight` (sliding costs no fidelity). One block-tridiagonal solve per
// vertex, over the keys that are free.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/complex.h"
#include "tutrace/progress.h"
#include "tutrace/prune_temporal.h"

namespace tutrace::detail {

struct KeyFitProblem {
  AnimatedPolygon local;               // [N x F] tracked positions in shape coordinates
  std::vector<Affine2> frame_transform;  // [F] shape -> image (identity when empty)
  Vec2 center;                           // the transforms' centre
  // [F * N] the 2x2 weight of each vertex's error in shape coordinates (A^T W A),
  // stored as (xx, xy, yy).
  std::vector<double> weight;
  // [N x F] what a key locked to its frame holds (empty: `local`, the fit's target).
  AnimatedPolygon own;
  // Applied to every fitted key's values [N] (not to locked ones, which hold a frame's
  // own shape): a constraint the least squares does not know, e.g. smooth handles.
  std::function<void(Vec2* values)> constrain;
  // How many times the shape crosses itself as hosts draw it at `frame` (a frame or a
  // half frame) from the keys around it: values [N] `from` at frame `from_key` and `to`
  // at `to_key` (the same key where one is held). Unset: the in-between's proper
  // crossings as a polygon, through the frame's transform (at a half frame the mean of
  // its two frames').
  std::function<std::size_t(int from_key, const Vec2* from, int to_key, const Vec2* to, double frame)> drawn_crossings;

  // Weights from the image positions' normals (each vertex's neighbours) and the transforms.
  static KeyFitProblem make(const AnimatedPolygon& local, const AnimatedPolygon& image,
                            const std::vector<Affine2>& frame_transform);
  int frames() const { return local.frame_count; }
  int vertices() const { return local.vertex_count; }
};

constexpr double kTangentialWeight = 0.05;

// Key values [keys.size() x N] for the given keys (sorted frame indices, first 0 and
// last F - 1). Keys outside [first_free, last_free] keep the values in `values`
// (which must then be sized); values is resized and filled for the free ones.
void fitKeys(const KeyFitProblem& problem, const std::vector<int>& keys, int first_free, int last_free,
             std::vector<Vec2>& values, const double* frame_weight = nullptr);

// The interpolated local polygon at frame f between keys j and j + 1.
void interpolate(const std::vector<int>& keys, const std::vector<Vec2>& values, int n, int j, int f, Vec2* out);

// How far the in-between `image_shape` (image coordinates) at frame f strays; safe to
// call from several threads at once.
using FrameDeviation = std::function<double(int f, const Polygon& image_shape)>;

// How far a closed run of samples strays, from each sample's stray `deviation(k,
// floor)` (exact above `floor`, at most it below): a stray counts in full where two
// consecutive samples share it, at half where one sample is alone. The boundary's own
// pixel steps (a sharp tip blunted differently on every frame, a pixel flipping) move
// single samples by a pixel or two, which no key should chase, while a corner cut by
// more than twice the bound still is one.
template <class SampleDeviation>
double pairedStray(int samples, SampleDeviation&& deviation) {
  double worst = 0.0;
  double previous = deviation(samples - 1, 0.0);
  for (int k = 0; k < samples; ++k) {
    // Exact above `worst`: below it neither term can raise it (a query that stops
    // early returns at most the floor, and `previous` only meets later, larger floors).
    const double d = deviation(k, worst);
    worst = std::max({worst, std::min(d, previous), 0.5 * d});
    previous = d;
  }
  return worst;
}

// The fewest keys found such that, with the keys fitted, every frame's deviation is
// at most theta: the worst frame becomes a key (its neighbours refitted) until all are
// within, then each key is dropped where its neighbours, refitted, still keep every
// frame within (theta_kf). Forced keys stay. Keys or in-betweens that cross themselves
// are fixed as in pruneTemporal (a key takes its own tracked position). Held keys
// (a local re-keying) stay too, and only frames of the open spans become keys.
FittedKeyResult selectFittedKeys(const KeyFitProblem& problem, const FrameDeviation& deviation,
                                 const TemporalPruneParams& params, const Progress& progress = {});

// The local in-between (shape coordinates) at frame f.
Polygon fittedInBetween(const KeyFitProblem& problem, const std::vector<int>& keys, const std::vector<Vec2>& values,
                        int f);

}  // namespace tutrace::detail
