// tutrace-make-shot NAME DIR [FRAMES [WIDTHxHEIGHT]]: writes one of the generated shots used by the
// tests and benchmarks as PNGs DIR/NNNN.png, for looking at them or running the CLI.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "synthetic_shots.h"
#include "truth_shots.h"

int main(int argc, char** argv) {
  using namespace tutrace::synthetic;
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s closing_slot|bump|nose|worm|fast|out_of_frame|noisy|rigid_orbit|noisy_rigid_orbit|"
                 "swimming_worm|breathing_blob|walking_legs DIR [FRAMES [WxH]]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  const int frames = argc > 3 ? std::atoi(argv[3]) : 0;
  auto pick = [&](int default_frames) { return frames > 0 ? frames : default_frames; };
  int width = 0, height = 0;
  if (argc > 4 && std::sscanf(argv[4], "%dx%d", &width, &height) != 2) {
    std::fprintf(stderr, "size must be WIDTHxHEIGHT, got %s\n", argv[4]);
    return 2;
  }
  const bool sized = width > 0 && height > 0;
  tutrace::MaskSequence shot;
  if (name == "closing_slot") shot = closingSlot(pick(40), sized ? width : 854, sized ? height : 480);
  else if (name == "bump") shot = bendingBump(pick(60), sized ? width : 480, sized ? height : 264);
  else if (name == "nose") shot = noseProfile(pick(40), sized ? width : 854, sized ? height : 480);
  else if (name == "worm") shot = crawlingWorm(pick(300), sized ? width : 480, sized ? height : 264);
  else if (name == "fast") shot = fastMover(pick(30), sized ? width : 1920, sized ? height : 1080);
  else if (name == "out_of_frame") shot = outOfFrame(pick(40), sized ? width : 854, sized ? height : 480);
  else if (name == "noisy") shot = noisyBoundary(pick(40), sized ? width : 854, sized ? height : 480);
  else if (name == "rigid_orbit") shot = rigidOrbit(pick(60), sized ? width : 854, sized ? height : 480).masks;
  else if (name == "noisy_rigid_orbit") shot = noisyRigidOrbit(pick(60), sized ? width : 854, sized ? height : 480).masks;
  else if (name == "swimming_worm") shot = swimmingWorm(pick(60), sized ? width : 854, sized ? height : 480).masks;
  else if (name == "breathing_blob") shot = breathingBlob(pick(60), sized ? width : 854, sized ? height : 480).masks;
  else if (name == "walking_legs") shot = walkingLegs(pick(60), sized ? width : 854, sized ? height : 480).masks;
  else {
    std::fprintf(stderr, "unknown shot %s\n", name.c_str());
    return 2;
  }
  writePngSequence(shot, argv[2]);
  std::printf("wrote %d frames %dx%d to %s\n", shot.frameCount(), shot.width, shot.height, argv[2]);
  return 0;
}
