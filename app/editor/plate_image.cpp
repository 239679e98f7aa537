// Plate decoding through stb_image (libstb), the same decoder the core uses.
#include "editor/plate_image.h"

#include <stb_image.h>

namespace tutrace::app {

bool loadPlateImage(const std::string& path, std::vector<std::uint8_t>* rgba, int* width, int* height) {
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), width, height, &channels, 4);
  if (!data) return false;
  rgba->assign(data, data + static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height) * 4);
  stbi_image_free(data);
  return true;
}

}  // namespace tutrace::app
