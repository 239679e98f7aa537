// Generated shots whose material points are known, for the motion metrics
// (tutrace/motion_metrics.h): each frame's outline is a closed polygon of the same
// samples, sample j being the same point of the object on every frame, and the masks
// are those outlines rasterized (then cleaned like real input). Deterministic.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/mask_sequence.h"

namespace tutrace::synthetic {

struct TruthShot {
  std::string name;
  std::vector<Polygon> outlines;  // one per frame, positive signedArea, the same sample count
  MaskSequence masks;

  // Where the point of the object at p, near frame `frame`'s outline, is at the next
  // frame: p's nearest point on the outline, as a position along the samples and an
  // offset along that edge's normal, carried to the next frame's outline (p itself on
  // the last frame). Thread-safe (it reads only).
  Vec2 flow(int frame, Vec2 p) const;

  struct FlowIndex;  // the outlines indexed for nearest-edge queries
  std::shared_ptr<const FlowIndex> index;
};

// A five-armed star orbiting the frame's centre at about 14 px a frame while it turns
// 5 degrees a frame.
TruthShot rigidOrbit(int frames = 60, int width = 854, int height = 480);
// The same, with fresh 1-px boundary noise every frame (withBoundaryNoise).
TruthShot noisyRigidOrbit(int frames = 60, int width = 854, int height = 480, unsigned seed = 11);
// A tapered worm swimming slowly right while a wave travels along its body.
TruthShot swimmingWorm(int frames = 60, int width = 854, int height = 480);
// A lobed blob whose radius oscillates (out and back in every 24 frames).
TruthShot breathingBlob(int frames = 60, int width = 854, int height = 480);
// A torso on two legs walking right, the legs swinging apart and back together (3 px
// apart) every 30 frames.
TruthShot walkingLegs(int frames = 60, int width = 854, int height = 480);
// All five at their default sizes.
std::vector<TruthShot> truthShots();

// A shape keyed on every frame whose points are every `step`-th sample of the truth
// outline, each moving `slide` samples further along it every frame (0: the points
// follow the object exactly).
AnimatedShape shapeFollowingTruth(const TruthShot& shot, int step, int slide = 0);

}  // namespace tutrace::synthetic
