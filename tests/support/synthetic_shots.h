// Generated mask sequences with known motion, for tests and benchmarks: each is a
// deterministic function of its arguments (seeded noise only where named), rendered
// by sampling an analytic shape at pixel centres, then cleaned like real input.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "tutrace/mask_sequence.h"

namespace tutrace::synthetic {

// A thick band whose centreline bends non-rigidly (a travelling wave), with a bump
// that grows out of its top side and recedes every 25 frames, at a new place each time.
MaskSequence bendingBump(int frames, int width = 480, int height = 264);

// A U whose slot narrows and closes for good at 70 % of the shot; the slot stays open
// at the top, so it never becomes a hole. Its walls end 1-2 px apart before closing.
MaskSequence closingSlot(int frames = 40, int width = 854, int height = 480);

// A head-like profile whose nose grows out and goes back in twice over the shot.
MaskSequence noseProfile(int frames = 40, int width = 854, int height = 480);

// A crawling worm (tapered body along a travelling sine wave) moving right.
MaskSequence crawlingWorm(int frames = 300, int width = 480, int height = 264);

// An ellipse with a notch crossing a 1920x1080 frame fast (about 40 px and 3 degrees a frame).
MaskSequence fastMover(int frames = 30, int width = 1920, int height = 1080);

// A blob that moves partly out of the left border and comes back.
MaskSequence outOfFrame(int frames = 40, int width = 854, int height = 480);

// A slowly deforming blob whose boundary pixels flip at random (1 px noise) every frame.
MaskSequence noisyBoundary(int frames = 40, int width = 854, int height = 480, unsigned seed = 7);
// The same blob without the noise.
MaskSequence cleanBoundary(int frames = 40, int width = 854, int height = 480);

// The frames as raw masks, each cleaned like real input (with the previous cleaned
// frame as the loader does).
MaskSequence assembleShot(std::vector<BitMask> raw);

// 1 px of noise: each pixel on either side of the boundary (4-neighbours differ)
// flipped with probability 0.3.
BitMask withBoundaryNoise(const BitMask& clean, std::mt19937& rng);

// Writes the raw masks as 8-bit PNGs dir/NNNN.png (created if needed).
void writePngSequence(const MaskSequence& masks, const std::string& dir);

}  // namespace tutrace::synthetic
