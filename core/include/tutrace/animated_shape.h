// The product: one closed shape of N control points keyed at K keyframes, linear
// between keys and held outside them: a polygon, or a cubic Bezier spline whose
// anchors carry in and out tangents keyed with them. This is what the JSON, the
// exporters and the editor read. Points are in pixels, origin top-left, y down (see
// geometry.h).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

struct Keyframe {
  int frame = 0;              // frame numbering of sequence_listing.h
  std::vector<Vec2> points;   // [vertex_count]
  // Bezier only, [vertex_count] each: offsets from the point to its control points.
  // Segment i runs from points[i] via points[i] + out[i] and points[i+1] + in[i+1].
  std::vector<Vec2> in = {}, out = {};
};

enum class CurveKind { Polygon, Bezier };
const char* curveKindName(CurveKind kind);  // "polygon", "bezier"

// A Bezier shape's anchors and tangents at one frame (the same shape as a key).
struct CurveFrame {
  Polygon points, in, out;
};

// The closed cubic spline through `points` as a polyline no farther than `tolerance`
// px from it: each segment cut uniformly into as many pieces as its control polygon's
// second differences need, one without handles left whole. Starts at points[0];
// every anchor is a vertex of it.
Polygon flattenBezier(const Polygon& points, const Polygon& in, const Polygon& out, double tolerance = 0.02);
// One segment of it, from p0 with controls p1, p2 to p3: appends p0 and the points
// inside the segment (not p3).
void appendFlattenedSegment(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance, Polygon& out);

// The control polygon of a closed spline, three entries per anchor:
// in_i, point_i, out_i as absolute positions (the cycle hosts draw as handles).
Polygon controlPolygon(const CurveFrame& curve);
// Its inverse: anchors and tangents from a control polygon of 3 x N entries.
CurveFrame curveFromControls(const Polygon& controls);

// How a shape's points map to the image: none (identity), similarity (translate,
// rotate, uniform scale about `center`) or a full 2x3 affine.
enum class TransformKind { None, Similarity, Affine };
const char* transformKindName(TransformKind kind);  // "none", "similarity", "affine"

// The linear part and offset of a transform about a centre:
// image = linear * (p - center) + center + translate, linear = [a c; b d], i.e.
// (x, y) -> (a x + c y, b x + d y) as in SVG's matrix(a, b, c, d, e, f).
struct Affine2 {
  double a = 1.0, b = 0.0, c = 0.0, d = 1.0;
  Vec2 translate;
  Vec2 apply(Vec2 p, Vec2 center) const {
    const Vec2 q = p - center;
    return Vec2{a * q.x + c * q.y, b * q.x + d * q.y} + center + translate;
  }
  // The inverse map (image -> shape coordinates); the identity when singular.
  Vec2 applyInverse(Vec2 image, Vec2 center) const;
  double determinant() const { return a * d - b * c; }
};

// One key of a transform track. Similarity keys interpolate translate, rotate
// (degrees, positive clockwise on screen, unwrapped) and scale; affine keys
// interpolate `linear`'s entries and translate.
struct TransformKey {
  int frame = 0;
  Vec2 translate;
  double rotate = 0.0;  // degrees
  double scale = 1.0;
  Affine2 linear;       // affine only (for similarity it is derived, see matrix())
  Affine2 similarityMatrix() const;  // translate, rotate and scale as one map
};

struct TransformTrack {
  TransformKind kind = TransformKind::None;
  Vec2 center;
  std::vector<TransformKey> keyframes;  // sorted by frame; empty = identity

  bool isIdentity() const { return kind == TransformKind::None || keyframes.empty(); }
  // The map at any (possibly fractional) frame, interpolated as above, held outside the keys.
  Affine2 at(double frame) const;
};

// A fill adds its area; a hole subtracts from its parent fill only.
enum class ShapeRole { Fill, Hole };
const char* shapeRoleName(ShapeRole role);  // "fill", "hole"

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct AnimatedShape {
  // Its place in a shape set (shape_set.h); a lone shape is an unnamed fill.
  std::string name = "object 1";
  int label = -1;                 // object id of a label map, -1 for none
  ShapeRole role = ShapeRole::Fill;
  int parent = -1;                // a hole's fill, as an index into ShapeSet::shapes
  std::optional<Rgb> colour;      // the label map's palette colour, when it has one

  int width = 0;
  int height = 0;
  double pixel_aspect = 1.0;
  double fps = 24.0;
  long long source_first_frame = 0;  // number of the first input file (e.g. 1001)
  int first_frame = 0;               // lifetime, inclusive, in the frame numbering
  int last_frame = 0;
  bool closed = true;
  CurveKind curve = CurveKind::Polygon;
  std::vector<char> corner;  // Bezier: [vertex_count], the anchor's tangents are free (else smooth, G1)
  // Points in the shape's own coordinates; the image position is transform.at(f)
  // applied to them (the identity when the track is empty).
  std::vector<Keyframe> keyframes;             // sorted by frame, each with vertexCount() points
  TransformTrack transform;
  std::map<std::string, double> params;        // the parameters that made it

  int vertexCount() const { return keyframes.empty() ? 0 : static_cast<int>(keyframes.front().points.size()); }
  int keyframeCount() const { return static_cast<int>(keyframes.size()); }
  bool hasKeyAt(int frame) const;  // whether one of `keyframes` is on `frame`

  // The polygon in image coordinates at any (possibly fractional) frame: the points
  // linear between the bracketing keys, held before the first and after the last,
  // then the transform at that frame.
  Polygon evaluate(double frame) const;
  // The same in the shape's own coordinates (before the transform).
  Polygon evaluateLocal(double frame) const;
  // Anchors and tangents in image coordinates (tangents through the transform's linear
  // part); empty tangents for a polygon.
  CurveFrame evaluateCurve(double frame) const;
  // The same in the shape's own coordinates (before the transform).
  CurveFrame evaluateCurveLocal(double frame) const;
  // What renders: the polygon, or the spline flattened within 0.02 px.
  Polygon outline(double frame) const;
  bool isBezier() const { return curve == CurveKind::Bezier; }
};

}  // namespace tutrace
