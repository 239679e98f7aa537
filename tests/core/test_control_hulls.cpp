// Control polygons kept apart: the hull tests on hand-made splines (apart, overlapping,
// chords that overlap whatever the handles), the handle shortening on keys and their
// in-betweens, and the product's curves on the real sequences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "curve/control_hulls.h"
#include "real_data.h"
#include "tutrace/animated_shape.h"
#include "tutrace/parameters.h"
#include "tutrace/pipeline.h"

namespace tutrace {
namespace {

struct AnchorHandles {
  Vec2 point, in, out;
};

Polygon controls(const std::vector<AnchorHandles>& anchors) {
  CurveFrame curve;
  for (const AnchorHandles& a : anchors) curve.points.push_back(a.point), curve.in.push_back(a.in), curve.out.push_back(a.out);
  return controlPolygon(curve);
}

// A thin U: two long sides 4 px apart, joined at the bottom and across the top. With
// `bulge`, the inner sides' handles bend towards each other by that much.
Polygon thinU(double bulge) {
  return controls({{{0, 0}, {0, 0}, {0, 0}},
                   {{0, 100}, {0, 0}, {0, 0}},
                   {{4, 100}, {0, 0}, {bulge, -30}},
                   {{4, 0}, {bulge, 30}, {0, 0}},
                   {{10, 0}, {0, 0}, {0, 0}},
                   {{10, 110}, {0, 0}, {0, 0}},
                   {{-6, 110}, {0, 0}, {0, 0}},
                   {{-6, 0}, {0, 0}, {0, 0}}});
}

TEST(ControlHulls, ACircleOfShortHandlesHasNoOverlap) {
  std::vector<AnchorHandles> anchors;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * M_PI * i / 12.0;
    const Vec2 p{100 + 50 * std::cos(a), 100 + 50 * std::sin(a)}, t{-std::sin(a) * 8.0, std::cos(a) * 8.0};
    anchors.push_back({p, -1.0 * t, t});
  }
  EXPECT_TRUE(detail::overlappingControlHulls(controls(anchors)).empty());
}

TEST(ControlHulls, HandlesBulgingAcrossAGapOverlapWhileTheChordsDoNot) {
  EXPECT_TRUE(detail::overlappingControlHulls(thinU(0.0)).empty());
  const std::vector<detail::HullOverlap> overlaps = detail::overlappingControlHulls(thinU(-6.0));
  ASSERT_FALSE(overlaps.empty());
  for (const detail::HullOverlap& o : overlaps) {
    EXPECT_FALSE(o.chords_overlap);
    EXPECT_TRUE(o.a == 2 || o.b == 2) << o.a << " " << o.b;  // the bulging segment, from anchor 2 to 3
  }
}

TEST(ControlHulls, NeighboursMeetingBeyondTheirAnchorAreFound) {
  // Anchor 1's out handle turns back over segment 0: the two hulls share more than anchor 1.
  const Polygon c = controls({{{0, 0}, {0, 0}, {0, 0}},
                              {{50, 0}, {0, 0}, {-40, -5}},
                              {{60, 50}, {0, 0}, {0, 0}},
                              {{0, 50}, {0, 0}, {0, 0}}});
  const std::vector<detail::HullOverlap> overlaps = detail::overlappingControlHulls(c);
  ASSERT_EQ(overlaps.size(), 1u);
  EXPECT_EQ(overlaps[0].a, 0);
  EXPECT_EQ(overlaps[0].b, 1);
  EXPECT_FALSE(overlaps[0].chords_overlap);
}

FittedKeyResult twoKeys(const Polygon& first, const Polygon& last, int last_frame) {
  FittedKeyResult keys;
  keys.keyframes = {0, last_frame};
  keys.key_points = {first, last};
  return keys;
}

Polygon interpolated(const FittedKeyResult& keys, double t) {
  const double w = t / keys.keyframes.back();
  Polygon out;
  for (std::size_t i = 0; i < keys.key_points[0].size(); ++i)
    out.push_back(keys.key_points[0][i] + w * (keys.key_points[1][i] - keys.key_points[0][i]));
  return out;
}

// Each handle of `after` is the same handle of `before`, no longer and not turned; the
// anchors did not move.
void expectOnlyShortened(const Polygon& before, const Polygon& after) {
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (i % 3 == 1) {
      EXPECT_EQ(after[i], before[i]) << "anchor " << i / 3 << " moved";
      continue;
    }
    const Vec2 anchor = before[i % 3 == 0 ? i + 1 : i - 1];
    const Vec2 was = before[i] - anchor, is = after[i] - anchor;
    EXPECT_NEAR(cross(was, is), 0.0, 1e-9) << "handle " << i << " turned";
    EXPECT_LE(std::hypot(is.x, is.y), std::hypot(was.x, was.y)) << "handle " << i << " grew";
    EXPECT_GE(dot(was, is), 0.0) << "handle " << i << " reversed";
  }
}

double handleLength(const Polygon& c, int anchor) {
  const Vec2 out = c[3 * anchor + 2] - c[3 * anchor + 1];
  return std::hypot(out.x, out.y);
}

TEST(ControlHulls, ShorteningPartsEveryFrameAndHalfFrameAndKeepsAnchorsAndDirections) {
  const Polygon clear = thinU(0.0), bulging = thinU(-6.0);
  FittedKeyResult keys = twoKeys(clear, bulging, 6);
  ASSERT_FALSE(detail::overlappingControlHulls(interpolated(keys, 4.5)).empty());
  EXPECT_GE(detail::separateControlHulls(keys, 7), 1);
  for (int half = 0; half <= 12; ++half)
    EXPECT_TRUE(detail::overlappingControlHulls(interpolated(keys, 0.5 * half)).empty()) << half;
  expectOnlyShortened(clear, keys.key_points[0]);
  expectOnlyShortened(bulging, keys.key_points[1]);
  EXPECT_LT(handleLength(keys.key_points[1], 2), handleLength(bulging, 2));
  EXPECT_GT(handleLength(keys.key_points[1], 2), 0.0);  // halved, not dropped
  // The other side of the U and the top keep their (zero) handles: only the bulge moved.
  for (const int anchor : {0, 1, 4, 5, 6, 7}) EXPECT_EQ(handleLength(keys.key_points[1], anchor), 0.0);
}

TEST(ControlHulls, ChordsThatOverlapKeepTheirHandles) {
  // A spike folded back along the x axis: segments 0 and 2 lie on each other whatever
  // their handles, so none is shortened.
  const Polygon folded = controls({{{0, 0}, {0, 0}, {10, 3}},
                                   {{40, 0}, {0, 0}, {0, 0}},
                                   {{20, 0}, {0, 0}, {0, 0}},
                                   {{30, 0}, {0, 0}, {0, 0}},
                                   {{30, 40}, {0, 0}, {0, 0}}});
  std::vector<detail::HullOverlap> overlaps = detail::overlappingControlHulls(folded);
  ASSERT_FALSE(overlaps.empty());
  bool chords = false;
  for (const detail::HullOverlap& o : overlaps) chords |= o.chords_overlap;
  EXPECT_TRUE(chords);
  FittedKeyResult keys = twoKeys(folded, folded, 3);
  EXPECT_EQ(detail::separateControlHulls(keys, 4), 0);
  EXPECT_EQ(keys.key_points[0], folded);
}

// The product's curves on every frame and half frame of each real sequence: where no
// frame holds anchors folded back (chords that meet, which handles cannot part), every
// two segments' hulls are apart. Near folds, the segments overlapping the folded ones
// keep their handles, and the frames left overlapping are counted.
TEST(ControlHulls, RealSequencesKeepHullsApartWhereNoAnchorsFoldBack) {
  int clear_sequences = 0;
  for (const char* name : {"blackswan", "car-roundabout", "car-shadow", "cows", "mallard-water", "paragliding", "parkour"}) {
    const auto masks = std::make_shared<MaskSequence>(loadMaskSequence((realDataFolder() / name).string(), {}));
    Pipeline pipeline(masks);
    const AnimatedShape shape = pipeline.run(productDefaults(masks->width, masks->height)).shape;
    ASSERT_TRUE(shape.isBezier()) << name;
    int folded = 0, overlapping = 0;
    for (int half = 2 * shape.first_frame; half <= 2 * shape.last_frame; ++half) {
      const std::vector<detail::HullOverlap> overlaps =
          detail::overlappingControlHulls(controlPolygon(shape.evaluateCurveLocal(0.5 * half)));
      overlapping += !overlaps.empty();
      for (const detail::HullOverlap& o : overlaps)
        if (o.chords_overlap) {
          ++folded;
          break;
        }
    }
    if (folded == 0) {
      EXPECT_EQ(overlapping, 0) << name;
      ++clear_sequences;
    }
    std::printf("%s: of %d frames and half frames, %d hold anchors folded back and %d overlapping hulls\n", name,
                2 * (shape.last_frame - shape.first_frame) + 1, folded, overlapping);
  }
  EXPECT_GE(clear_sequences, 4);
}

}  // namespace
}  // namespace tutrace
