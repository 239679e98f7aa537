// What an artist sees of an animated shape, on any AnimatedShape and always through
// evaluate() (its transform track included): how far the outline strays from the masks'
// boundaries, how many keys it takes, how its points slide and swim along the outline,
// whether a point jumps, and what the in-between (half) frames look like. The masks'
// side (their traced boundaries and how far each moves from frame to frame) depends on
// the masks alone and is built once per sequence (MaskBoundaries).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/mask_sequence.h"
#include "tutrace/matching.h"
#include "tutrace/progress.h"
#include "tutrace/shape_set.h"

namespace tutrace {

struct DistanceStats {
  double mean = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;  // px; percentiles by nearest rank
  long long samples = 0;
};
// The statistics of `values` (reordered); all zero when empty.
DistanceStats summarizeDistances(std::vector<double>& values);

// Every boundary of every cleaned mask (MaskSequence::cleaned) as crack midpoints, one
// closed polygon per boundary (traceAllBoundaryMidpoints), indexed for distance queries,
// and the two-way distances between consecutive frames' boundaries. Frames by index
// i in [0, frameCount()), frame number firstFrame() + i.
class MaskBoundaries {
 public:
  explicit MaskBoundaries(const MaskSequence& masks);
  ~MaskBoundaries();
  MaskBoundaries(const MaskBoundaries&) = delete;
  MaskBoundaries& operator=(const MaskBoundaries&) = delete;

  int firstFrame() const { return first_frame_; }
  int frameCount() const { return static_cast<int>(loops_.size()); }
  const std::vector<Polygon>& loops(int i) const { return loops_[static_cast<std::size_t>(i)]; }
  bool empty(int i) const { return loops(i).empty(); }
  std::size_t midpointCount(int i) const;  // over all of frame i's boundaries
  // Distance from p to the nearest boundary of frame i (to the polygons through its
  // crack midpoints); infinity for an empty mask.
  double distanceTo(int i, Vec2 p) const;

  // How far the boundary itself moves from frame i to i + 1: the distances from each
  // crack midpoint of either frame to the other frame's boundary, pooled. Zero when
  // either mask is empty.
  struct PairMotion {
    double mean = 0.0, p99 = 0.0;
  };
  const PairMotion& pairMotion(int i) const { return pairs_[static_cast<std::size_t>(i)]; }

  struct Index;  // private to core

 private:
  int first_frame_ = 0;
  std::vector<std::vector<Polygon>> loops_;
  std::unique_ptr<const Index> index_;
  std::vector<PairMotion> pairs_;  // [frameCount() - 1]
};

// 1. Edge distance: per frame, the distances from each crack midpoint of the mask to the
// shape's outline and from the outline (sampled every <= 0.5 px along each edge) to the
// mask's boundaries, pooled. A frame outside the shape's lifetime with an empty mask is
// skipped; one with foreground is counted in frames_without_shape, and a frame of the
// lifetime whose mask is empty in frames_without_mask (neither has a finite distance).
struct FrameEdgeDistance {
  int frame = 0;
  DistanceStats distance;
};
struct EdgeDistance {
  std::vector<FrameEdgeDistance> frames;  // the frames measured, in order
  DistanceStats shot;                     // every sample of every measured frame pooled
  int frames_without_shape = 0;
  int frames_without_mask = 0;
};
// `progress` only to cancel: Cancelled is thrown between frames.
EdgeDistance measureEdgeDistance(const AnimatedShape& shape, const MaskBoundaries& boundaries,
                                 const Progress& progress = {});
// The same for every living shape of a set at once: each boundary midpoint to the
// nearest outline of any shape, each outline to the nearest boundary.
EdgeDistance measureEdgeDistance(const ShapeSet& set, const MaskBoundaries& boundaries, const Progress& progress = {});

// 2. Keys, over a shot of `frames` frames.
struct KeyCounts {
  int vertices = 0;              // N
  int point_keys = 0;            // K
  int frames = 0;                // F
  double keys_per_frame = 0.0;   // K / F
  int transform_keys = 0;        // T (0 for an identity track)
  long long complexity = 0;      // N K + 4 T
  // Consecutive points of a key closer than kStackedPointPx in the image, over every
  // key: an artist sees each pair as one point and cannot pull them apart.
  long long stacked_points = 0;
  std::vector<int> stacked_frames;  // the keys holding them
};
constexpr double kStackedPointPx = 0.5;
KeyCounts countKeys(const AnimatedShape& shape, int frames);

// 3. Slide and swim of the vertices, evaluated at every frame of the lifetime: each
// vertex's motion from f to f + 1 after removing the frame's rigid motion. Slide = mean
// |tangential component| (tangent: between its two neighbours at f + 1; a vertex whose
// neighbours coincide is left out), swim = mean full length of that residual, px/frame.
// rigid[j] carries frame rigid_first_frame + j onto the next (PipelineResult::matches'
// transforms); a pair without one takes the identity.
struct VertexMotion {
  double slide_px = 0.0;
  double swim_px = 0.0;
};
VertexMotion measureVertexMotion(const AnimatedShape& shape, const std::vector<RigidTransform>& rigid = {},
                                 int rigid_first_frame = 0);
// The motions of a pipeline run's matches, for rigid above.
std::vector<RigidTransform> rigidMotions(const std::vector<FrameMatch>& matches);

// With ground truth: flow(f, p) carries a point p of the object near frame f's outline
// to where that point of the object is at frame f + 1. Called from several threads at
// once. Swim vs truth = mean |x_i(f + 1) - flow(f, x_i(f))| over the vertices and pairs;
// the object's own motion = mean |flow(f, m) - m| over the crack midpoints m of frame f.
using TruthFlow = std::function<Vec2(int frame, Vec2 p)>;
struct TruthSwim {
  double swim_px = 0.0;
  double object_motion_px = 0.0;
  double percent = 0.0;  // 100 swim / object motion
};
TruthSwim measureTruthSwim(const AnimatedShape& shape, const MaskBoundaries& boundaries, const TruthFlow& flow);

// 4. Jumps: a vertex jumps between frames f and f + 1 when it moves farther than
// 2 p99 + 3 px, p99 of the boundary's own motion (MaskBoundaries::pairMotion). Pairs
// with both frames in the lifetime and both masks non-empty.
struct Jumps {
  long long count = 0;          // jumping (vertex, frame pair)s
  std::vector<int> frames;      // f of each pair f -> f + 1 with a jump
  double worst_ratio = 0.0;     // largest move / (2 p99 + 3) over every vertex and pair
};
Jumps findJumps(const AnimatedShape& shape, const MaskBoundaries& boundaries);
double jumpThreshold(const MaskBoundaries::PairMotion& motion);

// 5. Half frames: the shape at every t + 0.5 between two frames of the lifetime whose
// masks are non-empty. One crosses when its polygon has a proper crossing; one strays
// when the mean distance of its outline (sampled as in 1) to the nearer of the two
// frames' boundaries exceeds 1 px + half the boundaries' mean two-way distance.
struct HalfFrames {
  int measured = 0;
  std::vector<int> crossing_frames;  // t of each crossing t + 0.5
  std::vector<int> astray_frames;    // t of each t + 0.5 that strays
  double worst_excess_px = 0.0;  // largest mean distance - allowance (0 when none strays)
  std::vector<int> failedFrames() const;  // t of each t + 0.5 that crosses or strays, ascending
};
// `progress` only to cancel, as measureEdgeDistance's.
HalfFrames measureHalfFrames(const AnimatedShape& shape, const MaskBoundaries& boundaries, const Progress& progress = {});

// All of the above; truth swim only with a flow.
struct MotionOptions {
  std::vector<RigidTransform> rigid;  // as measureVertexMotion's, from the masks' first frame
  TruthFlow truth;
};
struct MotionMetrics {
  EdgeDistance edge;
  KeyCounts keys;
  VertexMotion motion;
  bool has_truth = false;
  TruthSwim truth;
  Jumps jumps;
  HalfFrames half_frames;
};
// Reports progress between its parts; throws Cancelled once asked to stop.
MotionMetrics measureMotion(const AnimatedShape& shape, const MaskBoundaries& boundaries, const MotionOptions& options = {},
                            const Progress& progress = {});

}  // namespace tutrace
