// An OpenGL 3.3 core context with no display: Mesa's OSMesa (llvmpipe) rendering into
// a client RGBA buffer. libOSMesa is opened at run time (dlopen) so the GUI binary
// never links it next to libGL (their symbols clash); nothing here touches GLFW.
// Used by `tutrace-gui --headless` and the screenshot / interaction tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tutrace::gl {

class OffscreenContext {
 public:
  OffscreenContext() = default;
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Creates the context, makes it current and fills gl::api. Returns false with
  // `error()` set when OSMesa is missing or refuses a 3.3 core context.
  bool create(int width, int height);
  const std::string& error() const { return error_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // The rendered image as RGBA8, top row first (OSMesa stores rows bottom-up).
  std::vector<std::uint8_t> readPixels() const;

 private:
  void* library_ = nullptr;
  void* context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0;
  int height_ = 0;
  std::string error_;
};

}  // namespace tutrace::gl
