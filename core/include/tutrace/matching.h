// Stage 2, contour matching (paper section 5): rigid ICP between consecutive dense
// contours, then nearest neighbours after alignment, in both directions.
// Input: the dense contours of frames f and f+1. Output: the transform and, for each
// vertex, the matched vertex of the other frame (or -1), which become temporal edges.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

struct MatchParams {
  int n_iter = 20;               // ICP iterations
  bool similarity = false;       // also estimate a uniform scale (objects change size)
  double trim_fraction = 0.1;    // worst pairs dropped from each ICP solve
  double min_normal_dot = 0.5;   // cos 60 deg: a match whose contour normals disagree more is rejected
  // A match much longer than the frame pair's median match (after alignment) is a
  // jump, not motion: rejected past max(length_factor x median, length_floor px).
  double length_factor = 5.0;
  double length_floor = 3.0;
  int candidates = 8;            // nearest vertices examined per match before giving up (-1)
  bool operator==(const MatchParams&) const = default;
};

// x' = scale * R(angle) * x + translation. Never a reflection.
struct RigidTransform {
  double angle = 0.0;  // radians
  double scale = 1.0;
  Vec2 translation;
  Vec2 apply(Vec2 p) const;
  Vec2 rotate(Vec2 v) const;  // rotation only (for normals)
  RigidTransform inverse() const;
};

// A RigidTransform with its sin/cos computed once, for per-vertex loops (apply() and
// rotate() above recompute them on every call, through this type: same results).
struct PreparedTransform {
  double c, s, scale;
  Vec2 translation;
  explicit PreparedTransform(const RigidTransform& r)
      : c(std::cos(r.angle)), s(std::sin(r.angle)), scale(r.scale), translation(r.translation) {}
  Vec2 rotate(Vec2 v) const { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  Vec2 apply(Vec2 p) const { return scale * rotate(p) + translation; }
};

// Best transform of `source` onto `target`: point-to-point ICP initialised from the
// offset between the arc-length weighted centroids. Each iteration pairs every
// transformed source vertex with the closest point of the target contour (on the
// edges around its nearest target vertex), drops the worst trim_fraction of pairs
// and solves a closed-form 2-D Procrustes (plus uniform scale with `similarity`).
// Stops after n_iter iterations or once no vertex moves by 1e-4 px. Identity when
// either polygon is empty. Deterministic.
RigidTransform registerContours(const Polygon& source, const Polygon& target, const MatchParams& params);

struct FrameMatch {
  RigidTransform transform;   // maps frame f onto frame f+1
  std::vector<int> forward;   // [vertices of f]   matched vertex in f+1, or -1
  std::vector<int> backward;  // [vertices of f+1] matched vertex in f, or -1
  double rms_residual = 0.0;  // px, of the aligned forward matches
};

// Outward unit vertex normals of a closed polygon with positive signedArea:
// unit bisector of the adjacent edges' normals, pointing out of the shape.
// A polygon with negative signedArea is handled too (normals still point out).
// Zero-length edges are skipped; a vertex with no usable edge gets (0, 0).
std::vector<Vec2> vertexNormals(const Polygon& polygon);

class KnnIndex2;  // private (core/src/match/knn.h)

// What matching derives from one contour alone: its normals and nearest-neighbour
// index. A frame is matched with both of its neighbours, so the pipeline prepares
// each contour once. Refers to `contour`, which must outlive it.
struct PreparedContour {
  explicit PreparedContour(const Polygon& contour);
  const Polygon* vertices;
  std::vector<Vec2> normals;               // vertexNormals(contour)
  std::shared_ptr<const KnnIndex2> index;  // null for an empty contour
};

// Matches frame f (`from`) to frame f+1 (`to`). Each vertex takes the nearest
// vertex of the other contour after alignment whose normal agrees (dot >=
// min_normal_dot); -1 when none of its nearest candidates agrees.
FrameMatch matchContours(const Polygon& from, const Polygon& to, const MatchParams& params);
// The same from contours prepared once (same result).
FrameMatch matchContours(const PreparedContour& from, const PreparedContour& to, const MatchParams& params);

}  // namespace tutrace
