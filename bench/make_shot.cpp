// tutrace-make-shot NAME DIR [FRAMES]: writes one of the generated shots used by the
// tests and benchmarks as PNGs DIR/NNNN.png, for looking at them or running the CLI.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "synthetic_shots.h"

int main(int argc, char** argv) {
  using namespace tutrace::synthetic;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s closing_slot|bump|nose|worm|fast|out_of_frame|noisy DIR [FRAMES]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  const int frames = argc > 3 ? std::atoi(argv[3]) : 0;
  auto pick = [&](int default_frames) { return frames > 0 ? frames : default_frames; };
  tutrace::MaskSequence shot;
  if (name == "closing_slot") shot = closingSlot(pick(40));
  else if (name == "bump") shot = bendingBump(pick(60));
  else if (name == "nose") shot = noseProfile(pick(40));
  else if (name == "worm") shot = crawlingWorm(pick(300));
  else if (name == "fast") shot = fastMover(pick(30));
  else if (name == "out_of_frame") shot = outOfFrame(pick(40));
  else if (name == "noisy") shot = noisyBoundary(pick(40));
  else {
    std::fprintf(stderr, "unknown shot %s\n", name.c_str());
    return 2;
  }
  writePngSequence(shot, argv[2]);
  std::printf("wrote %d frames %dx%d to %s\n", shot.frameCount(), shot.width, shot.height, argv[2]);
  return 0;
}
