// Tests of mask cleaning: 8-connected labelling, hole filling, component choice.
#include "tutrace/mask_cleaning.h"

#include <gtest/gtest.h>

namespace tutrace {
namespace {

BitMask rect(int w, int h, int x0, int y0, int x1, int y1, BitMask m = {}) {
  if (m.empty()) m = BitMask(w, h);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) m.set(x, y);
  return m;
}

// The word-at-a-time span helpers cleaning uses, against pixel-by-pixel references,
// on spans that start, end and cross 64-pixel word boundaries.
TEST(BitMaskSpans, SetAndCountMatchPixelLoops) {
  const int w = 200;
  for (int x0 : {0, 1, 63, 64, 65, 127, 150}) {
    for (int x1 : {x0, x0 + 1, 64, 128, 129, 199, 200}) {
      if (x1 < x0) continue;
      BitMask by_span(w, 2), by_pixel(w, 2);
      by_span.setSpan(1, x0, x1);
      for (int x = x0; x < x1; ++x) by_pixel.set(x, 1);
      EXPECT_EQ(by_span, by_pixel) << x0 << ".." << x1;
      BitMask pattern(w, 2);
      for (int x = 0; x < w; x += 3) pattern.set(x, 1);
      int expected = 0;
      for (int x = x0; x < x1; ++x) expected += pattern.get(x, 1) ? 1 : 0;
      EXPECT_EQ(pattern.countSpan(1, x0, x1), expected) << x0 << ".." << x1;
    }
  }
}

TEST(MaskCleaning, DiagonalPairIsOneComponent) {
  BitMask m(4, 4);
  m.set(1, 1);
  m.set(2, 2);
  ComponentLabels labels = labelComponents8(m);
  ASSERT_EQ(labels.count(), 1);
  EXPECT_EQ(labels.area[0], 2);
  EXPECT_EQ(labels.label[1 * 4 + 1], 0);
  EXPECT_EQ(labels.label[2 * 4 + 2], 0);
  EXPECT_EQ(labels.label[0], -1);
}

TEST(MaskCleaning, LabelsInRasterOrderAndUShapeMerges) {
  // A "U": two arms that only join at the bottom must end as one component; a
  // separate dot to the right, first seen later in raster order, gets id 1.
  BitMask m(10, 6);
  m = rect(10, 6, 0, 0, 1, 5, m);
  m = rect(10, 6, 4, 0, 5, 5, m);
  m = rect(10, 6, 0, 4, 5, 5, m);
  m.set(8, 2);
  ComponentLabels labels = labelComponents8(m);
  ASSERT_EQ(labels.count(), 2);
  EXPECT_EQ(labels.area[0], 13);
  EXPECT_EQ(labels.area[1], 1);
  EXPECT_EQ(labels.label[2 * 10 + 8], 1);
}

TEST(MaskCleaning, HoleIsFilled) {
  BitMask ring = rect(9, 9, 1, 1, 8, 8);
  for (int y = 3; y < 6; ++y)
    for (int x = 3; x < 6; ++x) ring.set(x, y, false);
  int holes = -1;
  BitMask filled = fillHoles(ring, &holes);
  EXPECT_EQ(holes, 1);
  EXPECT_EQ(filled, rect(9, 9, 1, 1, 8, 8));
}

TEST(MaskCleaning, BackgroundTouchingBorderIsNotAHole) {
  // A "C" open to the right border: its inside reaches the border.
  BitMask c = rect(6, 6, 0, 0, 6, 6);
  for (int y = 2; y < 4; ++y)
    for (int x = 2; x < 6; ++x) c.set(x, y, false);
  int holes = -1;
  EXPECT_EQ(fillHoles(c, &holes), c);
  EXPECT_EQ(holes, 0);
}

TEST(MaskCleaning, DiagonalGapIsStillAHoleFor4ConnectedBackground) {
  // Foreground closed only diagonally: 4-connected background cannot leak through a
  // diagonal, so the centre is a hole (dual of 8-connected foreground).
  BitMask m(5, 5);
  m.set(2, 1);
  m.set(1, 2);
  m.set(3, 2);
  m.set(2, 3);
  int holes = -1;
  BitMask filled = fillHoles(m, &holes);
  EXPECT_EQ(holes, 1);
  EXPECT_TRUE(filled.get(2, 2));
}

TEST(MaskCleaning, TwoHolesCounted) {
  BitMask m = rect(12, 6, 0, 0, 12, 6);
  m.set(2, 2, false);
  m.set(8, 3, false);
  m.set(9, 3, false);
  int holes = 0;
  fillHoles(m, &holes);
  EXPECT_EQ(holes, 2);
}

TEST(MaskCleaning, KeepsLargestThenFollowsOverlap) {
  // Frame 0: big blob left (area 36), small blob right (area 16): keep the big one.
  BitMask f0 = rect(20, 10, 0, 0, 6, 6);
  f0 = rect(20, 10, 14, 0, 18, 4, f0);
  CleanResult r0 = cleanMask(f0, nullptr);
  EXPECT_EQ(r0.component_count, 2);
  EXPECT_FALSE(r0.chose_non_largest);
  EXPECT_EQ(r0.cleaned, rect(20, 10, 0, 0, 6, 6));
  // Frame 1: the left blob shrinks (area 9), the right one grows (area 49): the
  // choice follows the overlap with frame 0's choice, not the size.
  BitMask f1 = rect(20, 10, 1, 1, 4, 4);
  f1 = rect(20, 10, 12, 0, 19, 7, f1);
  CleanResult r1 = cleanMask(f1, &r0.cleaned);
  EXPECT_EQ(r1.component_count, 2);
  EXPECT_TRUE(r1.chose_non_largest);
  EXPECT_EQ(r1.cleaned, rect(20, 10, 1, 1, 4, 4));
  // No overlap at all: fall back to the largest.
  BitMask f2 = rect(20, 10, 7, 7, 9, 9);
  f2 = rect(20, 10, 12, 0, 19, 7, f2);
  CleanResult r2 = cleanMask(f2, &r1.cleaned);
  EXPECT_FALSE(r2.chose_non_largest);
  EXPECT_EQ(r2.cleaned, rect(20, 10, 12, 0, 19, 7));
}

TEST(MaskCleaning, CleanFillsHolesOfChosenComponentAndIslands) {
  // A ring with an island inside: the ring is kept, the hole (with the island) filled.
  BitMask m = rect(11, 11, 0, 0, 11, 11);
  for (int y = 2; y < 9; ++y)
    for (int x = 2; x < 9; ++x) m.set(x, y, false);
  m.set(5, 5);
  CleanResult r = cleanMask(m, nullptr);
  EXPECT_EQ(r.component_count, 2);
  EXPECT_EQ(r.hole_count, 1);
  EXPECT_EQ(r.cleaned, rect(11, 11, 0, 0, 11, 11));
}

TEST(MaskCleaning, EmptyMaskGivesEmptyResult) {
  CleanResult r = cleanMask(BitMask(5, 4), nullptr);
  EXPECT_EQ(r.component_count, 0);
  EXPECT_EQ(r.cleaned.width(), 5);
  EXPECT_EQ(r.cleaned.countSet(), 0u);
}

TEST(MaskCleaning, LargeMaskIsFastAndDoesNotRecurse) {
  // A full 2000x2000 mask with a one-pixel-wide serpentine hole: deep flood fills.
  const int n = 2000;
  BitMask m = rect(n, n, 0, 0, n, n);
  for (int y = 2; y < n - 2; y += 2)
    for (int x = 2; x < n - 2; ++x) m.set(x, y, false);
  for (int y = 2; y < n - 3; y += 2) m.set((y / 2) % 2 ? 2 : n - 3, y + 1, false);
  int holes = 0;
  BitMask filled = fillHoles(m, &holes);
  EXPECT_EQ(holes, 1);
  EXPECT_EQ(filled.countSet(), static_cast<std::size_t>(n) * n);
  EXPECT_EQ(labelComponents8(m).count(), 1);
}

}  // namespace
}  // namespace tutrace
