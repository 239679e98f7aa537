// Fitted keys against segmentation noise: fresh 1 px boundary noise on every frame.
// The bound is against each frame's traced boundary, whose pixel steps it mostly
// does not chase; some still make keys (a noisy frame's in-between strays by the
// noise plus the interpolation), and these bounds keep that from growing.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "synthetic_shots.h"
#include "truth_shots.h"
#include "tutrace/pipeline.h"

namespace tutrace {
namespace {

int productKeys(const MaskSequence& shot) {
  auto masks = std::make_shared<MaskSequence>(shot);
  Pipeline pipeline(masks);
  return pipeline.run(productDefaults(masks->width, masks->height)).shape.keyframeCount();
}

TEST(KeyNoise, BoundaryNoiseAddsFewKeys) {
  const int clean = productKeys(synthetic::rigidOrbit().masks);
  const int noisy = productKeys(synthetic::noisyRigidOrbit().masks);
  std::printf("rigid orbit: K %d clean, %d with 1 px boundary noise\n", clean, noisy);
  EXPECT_LE(noisy, 3 * clean);
  const int blob = productKeys(synthetic::cleanBoundary()), noisy_blob = productKeys(synthetic::noisyBoundary());
  std::printf("deforming blob: K %d clean, %d with 1 px boundary noise\n", blob, noisy_blob);
  // The clean blob's transform is smoothed (its fit jitters), the noisy one's not
  // (the noise's own bending hides the jitter's): 13 and 26 keys.
  EXPECT_LE(noisy_blob, 2.0 * blob);
}

}  // namespace
}  // namespace tutrace
