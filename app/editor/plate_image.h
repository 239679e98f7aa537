// Decoding one plate (backdrop) frame to RGBA8 for the viewport.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tutrace::app {

// False when the file cannot be decoded; 16-bit and grey images become RGBA8.
bool loadPlateImage(const std::string& path, std::vector<std::uint8_t>* rgba, int* width, int* height);

}  // namespace tutrace::app
