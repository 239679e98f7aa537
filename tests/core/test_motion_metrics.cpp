// The motion metrics (tutrace/motion_metrics.h) on shapes whose answer is known: the
// traced boundary itself, shapes that follow the generated shots' material points
// exactly or slide along them, a leg-to-leg jump, a shape carried by a transform track.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "real_data.h"
#include "truth_shots.h"
#include "tutrace/contour.h"
#include "tutrace/motion_metrics.h"
#include "tutrace/pipeline.h"

namespace tutrace {
namespace {

AnimatedShape shapeOfPolygons(const MaskSequence& masks, const std::vector<Polygon>& polygons) {
  AnimatedShape shape;
  shape.width = masks.width;
  shape.height = masks.height;
  shape.first_frame = masks.first_frame;
  shape.last_frame = masks.lastFrame();
  for (std::size_t i = 0; i < polygons.size(); ++i) shape.keyframes.push_back({masks.first_frame + static_cast<int>(i), polygons[i]});
  return shape;
}

// The same number of points on every frame: polygons resampled to `count` points by index.
Polygon resampled(const Polygon& polygon, int count) {
  Polygon out;
  for (int j = 0; j < count; ++j) out.push_back(polygon[polygon.size() * static_cast<std::size_t>(j) / static_cast<std::size_t>(count)]);
  return out;
}

TEST(MotionMetrics, DistanceStatsByNearestRank) {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);
  const DistanceStats s = summarizeDistances(values);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_EQ(s.p95, 95.0);
  EXPECT_EQ(s.p99, 99.0);
  EXPECT_EQ(s.max, 100.0);
  EXPECT_EQ(s.samples, 100);
  std::vector<double> none;
  EXPECT_EQ(summarizeDistances(none).max, 0.0);
}

TEST(MotionMetrics, EveryBoundaryOfAMaskIsTraced) {
  // A square with a square hole, and a second square apart.
  BitMask mask(40, 30);
  for (int y = 2; y < 20; ++y)
    for (int x = 2; x < 20; ++x)
      if (x < 8 || x >= 14 || y < 8 || y >= 14) mask.set(x, y);
  for (int y = 5; y < 11; ++y)
    for (int x = 30; x < 36; ++x) mask.set(x, y);
  const std::vector<Polygon> loops = traceAllBoundaryMidpoints(mask);
  ASSERT_EQ(loops.size(), 3u);
  EXPECT_EQ(loops[0], traceBoundaryMidpoints(mask));  // the first component's outer boundary
  EXPECT_EQ(loops[0].size(), 4u * 18);
  EXPECT_EQ(loops[1].size(), 4u * 6);   // the second square (its top row comes before the hole's)
  EXPECT_EQ(loops[2].size(), 4u * 6);   // the hole, the other way round
  EXPECT_GT(signedArea(loops[0]), 0.0);
  EXPECT_GT(signedArea(loops[1]), 0.0);
  EXPECT_LT(signedArea(loops[2]), 0.0);
  EXPECT_TRUE(traceAllBoundaryMidpoints(BitMask(8, 8)).empty());

  // A shape around the first square only is far from the second one's boundary.
  MaskSequence masks;
  masks.width = 40;
  masks.height = 30;
  masks.cleaned = {mask};
  const MaskBoundaries boundaries(masks);
  EXPECT_LT(boundaries.distanceTo(0, {11.0, 8.0}), 1e-12);  // on the hole's boundary
  const EdgeDistance edge = measureEdgeDistance(shapeOfPolygons(masks, {loops[0]}), boundaries);
  EXPECT_GT(edge.shot.max, 10.0);
}

TEST(MotionMetrics, TheTracedBoundaryIsWithinHalfAPixel) {
  const synthetic::TruthShot shot = synthetic::rigidOrbit(12);
  const MaskBoundaries boundaries(shot.masks);
  std::vector<Polygon> midpoints, corners;
  for (const BitMask& m : shot.masks.cleaned) {
    midpoints.push_back(traceBoundaryMidpoints(m));
    corners.push_back(traceBoundaryCorners(m));
  }
  // Keys of different sizes are fine for the edge distance, which reads one frame at a time.
  for (const std::vector<Polygon>* polygons : {&midpoints, &corners}) {
    const EdgeDistance edge = measureEdgeDistance(shapeOfPolygons(shot.masks, *polygons), boundaries);
    ASSERT_EQ(edge.frames.size(), 12u);
    EXPECT_LE(edge.shot.max, 0.5 + 1e-9);
    EXPECT_LT(edge.shot.mean, 0.25);
    EXPECT_EQ(edge.frames_without_shape, 0);
  }
  // 2 px outside the object: about 2 px.
  std::vector<Polygon> grown;
  for (const Polygon& outline : shot.outlines) {
    Polygon g;
    const std::vector<Vec2> normals = vertexNormals(outline);
    for (std::size_t j = 0; j < outline.size(); ++j) g.push_back(outline[j] + 2.0 * normals[j]);
    grown.push_back(resampled(g, 180));
  }
  const EdgeDistance edge = measureEdgeDistance(shapeOfPolygons(shot.masks, grown), boundaries);
  EXPECT_NEAR(edge.shot.mean, 2.0, 0.4);
}

TEST(MotionMetrics, FramesOutsideTheLifetime) {
  synthetic::TruthShot shot = synthetic::rigidOrbit(6);
  shot.masks.cleaned[5] = BitMask(shot.masks.width, shot.masks.height);  // empty, after the lifetime: skipped
  const MaskBoundaries boundaries(shot.masks);
  AnimatedShape shape = synthetic::shapeFollowingTruth(shot, 4);
  shape.first_frame = 1;  // frame 0 has foreground and no shape
  shape.last_frame = 4;
  const EdgeDistance edge = measureEdgeDistance(shape, boundaries);
  EXPECT_EQ(edge.frames.size(), 4u);
  EXPECT_EQ(edge.frames_without_shape, 1);
  EXPECT_EQ(edge.frames_without_mask, 0);
  EXPECT_LT(edge.shot.max, 1.0);
}

TEST(MotionMetrics, SwimAgainstTheTruth) {
  for (const synthetic::TruthShot& shot : synthetic::truthShots()) {
    SCOPED_TRACE(shot.name);
    ASSERT_EQ(shot.masks.frameCount(), 60);
    const MaskBoundaries boundaries(shot.masks);
    const TruthFlow flow = [&](int f, Vec2 p) { return shot.flow(f, p); };
    const TruthSwim following = measureTruthSwim(synthetic::shapeFollowingTruth(shot, 6), boundaries, flow);
    EXPECT_LT(following.swim_px, 1e-6);
    EXPECT_GT(following.object_motion_px, 1.0);
    const TruthSwim sliding = measureTruthSwim(synthetic::shapeFollowingTruth(shot, 6, 4), boundaries, flow);
    EXPECT_GT(sliding.swim_px, 1.5);
    EXPECT_GT(sliding.percent, 10.0);
    const MotionMetrics all = measureMotion(synthetic::shapeFollowingTruth(shot, 6), boundaries, {{}, flow});
    EXPECT_TRUE(all.has_truth);
    EXPECT_EQ(all.truth.swim_px, following.swim_px);
    EXPECT_LT(all.edge.shot.mean, shot.name == "noisy_rigid_orbit" ? 1.0 : 0.5);
    EXPECT_EQ(all.jumps.count, 0);
    EXPECT_TRUE(all.half_frames.crossing_frames.empty());
    EXPECT_TRUE(all.half_frames.astray_frames.empty()) << all.half_frames.worst_excess_px;
    EXPECT_EQ(all.half_frames.measured, 59);
  }
}

// The orbit's exact rigid motion from frame f to f + 1, from two of its samples.
std::vector<RigidTransform> orbitMotions(const synthetic::TruthShot& shot) {
  std::vector<RigidTransform> motions;
  for (std::size_t f = 0; f + 1 < shot.outlines.size(); ++f) {
    const Polygon &a = shot.outlines[f], &b = shot.outlines[f + 1];
    const Vec2 da = a[360] - a[0], db = b[360] - b[0];
    RigidTransform t;
    t.angle = std::atan2(cross(da, db), dot(da, db));
    t.translation = b[0] - PreparedTransform(t).rotate(a[0]);
    motions.push_back(t);
  }
  return motions;
}

TEST(MotionMetrics, SlideAndSwimAfterTheRigidMotion) {
  const synthetic::TruthShot shot = synthetic::rigidOrbit();
  const std::vector<RigidTransform> motions = orbitMotions(shot);
  const AnimatedShape following = synthetic::shapeFollowingTruth(shot, 6);
  const VertexMotion rigid = measureVertexMotion(following, motions, shot.masks.first_frame);
  EXPECT_LT(rigid.slide_px, 1e-6);
  EXPECT_LT(rigid.swim_px, 1e-6);
  const VertexMotion raw = measureVertexMotion(following);  // no motions: the orbit itself
  EXPECT_GT(raw.swim_px, 13.0);
  const VertexMotion sliding = measureVertexMotion(synthetic::shapeFollowingTruth(shot, 6, 4), motions, 0);
  EXPECT_GT(sliding.slide_px, 2.0);
  EXPECT_GT(sliding.swim_px, sliding.slide_px - 1e-9);
  // The pipeline's matches give the same figures through rigidMotions.
  std::vector<FrameMatch> matches(motions.size());
  for (std::size_t i = 0; i < motions.size(); ++i) matches[i].transform = motions[i];
  EXPECT_EQ(measureVertexMotion(following, rigidMotions(matches)).swim_px, rigid.swim_px);
}

TEST(MotionMetrics, TheJumpDetectorFiresOnALegToLegJump) {
  const synthetic::TruthShot shot = synthetic::walkingLegs();
  const MaskBoundaries boundaries(shot.masks);
  AnimatedShape shape = synthetic::shapeFollowingTruth(shot, 5);
  const Jumps smooth = findJumps(shape, boundaries);
  EXPECT_EQ(smooth.count, 0);
  EXPECT_GT(smooth.worst_ratio, 0.1);
  EXPECT_LT(smooth.worst_ratio, 1.0);
  // From frame 16 on (legs wide apart), the point nearest the right foot's inner corner
  // is on the left foot instead.
  const Polygon& outline = shot.outlines[15];
  auto nearest = [&](const Polygon& points, Vec2 p) {
    std::size_t best = 0;
    for (std::size_t v = 1; v < points.size(); ++v)
      if (distance(points[v], p) < distance(points[best], p)) best = v;
    return best;
  };
  const Keyframe& key = shape.keyframes[15];
  const Vec2 lowest_right = *std::max_element(outline.begin(), outline.end(), [](Vec2 a, Vec2 b) { return a.y + a.x < b.y + b.x; });
  const Vec2 lowest_left = *std::max_element(outline.begin(), outline.end(), [](Vec2 a, Vec2 b) { return a.y - a.x < b.y - b.x; });
  const std::size_t right = nearest(key.points, lowest_right), left = nearest(key.points, lowest_left);
  for (int f = 16; f < shot.masks.frameCount(); ++f)
    shape.keyframes[static_cast<std::size_t>(f)].points[right] = shape.keyframes[static_cast<std::size_t>(f)].points[left];
  const Jumps jumped = findJumps(shape, boundaries);
  EXPECT_EQ(jumped.count, 1);
  ASSERT_EQ(jumped.frames.size(), 1u);
  EXPECT_EQ(jumped.frames[0], 15);
  EXPECT_GT(jumped.worst_ratio, 3.0);
  EXPECT_GT(jumpThreshold(boundaries.pairMotion(15)), 3.0);
}

TEST(MotionMetrics, HalfFramesThatCollapseStrayAndCross) {
  const synthetic::TruthShot shot = synthetic::breathingBlob(8);
  const MaskBoundaries boundaries(shot.masks);
  // Every other key turned half way round: the in-betweens pass through the middle.
  AnimatedShape shape = synthetic::shapeFollowingTruth(shot, 8);
  for (std::size_t f = 1; f < shape.keyframes.size(); f += 2) {
    Polygon& points = shape.keyframes[f].points;
    std::rotate(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(points.size() / 2), points.end());
  }
  const HalfFrames half = measureHalfFrames(shape, boundaries);
  EXPECT_EQ(half.measured, 7);
  EXPECT_EQ(half.astray_frames.size(), 7u);
  EXPECT_GT(half.worst_excess_px, 20.0);
  // One point of frame 4 far out past the other side: the edges to it cross that side
  // on the way there and back.
  AnimatedShape spiked = synthetic::shapeFollowingTruth(shot, 8);
  spiked.keyframes[4].points[0].x = 20.0;  // the right-most point, taken to the left border
  const HalfFrames crossing = measureHalfFrames(spiked, boundaries);
  EXPECT_EQ(crossing.crossing_frames, (std::vector<int>{3, 4}));
}

TEST(MotionMetrics, TransformTracksAreMeasuredAsDrawn) {
  // The first frame's samples carried by one similarity key a frame: the rigid orbit.
  const synthetic::TruthShot shot = synthetic::rigidOrbit(20);
  const std::vector<RigidTransform> motions = orbitMotions(shot);
  AnimatedShape shape = synthetic::shapeFollowingTruth(shot, 6);
  shape.keyframes.resize(1);
  shape.transform.kind = TransformKind::Similarity;
  shape.transform.center = shot.outlines[0][0];
  RigidTransform total;  // frame 0 onto frame f
  for (int f = 0; f < 20; ++f) {
    if (f > 0) {
      const PreparedTransform step(motions[static_cast<std::size_t>(f - 1)]);
      total.translation = step.apply(total.translation);
      total.angle += motions[static_cast<std::size_t>(f - 1)].angle;
    }
    TransformKey key;
    key.frame = f;
    key.rotate = total.angle * 180.0 / std::numbers::pi;
    key.translate = total.apply(shape.transform.center) - shape.transform.center;
    shape.transform.keyframes.push_back(key);
  }
  const MaskBoundaries boundaries(shot.masks);
  const MotionMetrics m = measureMotion(shape, boundaries, {motions, [&](int f, Vec2 p) { return shot.flow(f, p); }});
  EXPECT_LT(m.edge.shot.mean, 0.5);
  EXPECT_LT(m.truth.swim_px, 1e-6);
  EXPECT_LT(m.motion.slide_px, 1e-6);
  EXPECT_EQ(m.keys.point_keys, 1);
  EXPECT_EQ(m.keys.transform_keys, 20);
  EXPECT_EQ(m.keys.complexity, static_cast<long long>(shape.vertexCount()) + 4 * 20);
  EXPECT_DOUBLE_EQ(m.keys.keys_per_frame, 1.0 / 20);
  // The same points without the track stay on frame 0.
  shape.transform = {};
  EXPECT_GT(measureEdgeDistance(shape, boundaries).shot.mean, 10.0);
  EXPECT_EQ(countKeys(shape, 20).transform_keys, 0);
}

// The product's shapes on the real sequences: close to the masks, every frame measured.
// The time is printed, not asserted (the bench measures speed).
TEST(MotionMetrics, RealSequencesAreMeasuredCloseToTheMasks) {
  std::error_code ec;
  int measured = 0;
  for (const auto& entry : std::filesystem::directory_iterator(realDataFolder(), ec)) {
    if (!entry.is_directory()) continue;
    auto masks = std::make_shared<MaskSequence>(loadMaskSequence(entry.path().string(), {}));
    Pipeline pipeline(masks);
    const PipelineResult result = pipeline.run(productDefaults(masks->width, masks->height));
    const auto start = std::chrono::steady_clock::now();
    const MotionMetrics m = measureMotion(result.shape, MaskBoundaries(*masks), {rigidMotions(*result.matches), {}});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-16s edge mean %.2f p99 %.2f max %.2f, K/F %.2f, slide %.2f swim %.2f, jumps %lld, %.3f s\n",
                entry.path().filename().c_str(), m.edge.shot.mean, m.edge.shot.p99, m.edge.shot.max,
                m.keys.keys_per_frame, m.motion.slide_px, m.motion.swim_px, m.jumps.count, seconds);
    EXPECT_LT(m.edge.shot.mean, 1.0);
    EXPECT_EQ(m.edge.frames.size(), static_cast<std::size_t>(masks->frameCount()));
    ++measured;
  }
  if (measured == 0) GTEST_SKIP() << "no real sequence in " << realDataFolder();
}

}  // namespace
}  // namespace tutrace
