// OSMesa context creation through dlopen (see offscreen_context.h for why).
#include "gl/offscreen_context.h"

#include <dlfcn.h>

#include <cstring>

#include "gl/gl_api.h"

namespace tutrace::gl {

namespace {

// From GL/osmesa.h (Mesa 22.3); spelled out so this file needs no GL header clash.
constexpr int kOsmesaFormat = 0x22;
constexpr int kOsmesaRgba = 0x1908;  // GL_RGBA
constexpr int kOsmesaDepthBits = 0x30;
constexpr int kOsmesaStencilBits = 0x31;
constexpr int kOsmesaAccumBits = 0x32;
constexpr int kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaMajor = 0x36;
constexpr int kOsmesaMinor = 0x37;

using CreateContextAttribs = void* (*)(const int*, void*);
using MakeCurrent = unsigned char (*)(void*, void*, unsigned int, int, int);
using DestroyContext = void (*)(void*);
using GetProcAddress = void* (*)(const char*);

GetProcAddress g_get_proc = nullptr;  // the loader gl::load needs as a plain function
void* osmesaProc(const char* name) { return g_get_proc ? g_get_proc(name) : nullptr; }

}  // namespace

OffscreenContext::~OffscreenContext() {
  if (context_ && library_) {
    if (auto destroy = reinterpret_cast<DestroyContext>(dlsym(library_, "OSMesaDestroyContext"))) destroy(context_);
  }
  // The library stays loaded: Mesa keeps thread-local state that outlives the context.
}

bool OffscreenContext::create(int width, int height) {
  width_ = width;
  height_ = height;
  library_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (!library_) library_ = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
  if (!library_) {
    error_ = "cannot load libOSMesa (Debian package libosmesa6): " + std::string(dlerror());
    return false;
  }
  auto create_context = reinterpret_cast<CreateContextAttribs>(dlsym(library_, "OSMesaCreateContextAttribs"));
  auto make_current = reinterpret_cast<MakeCurrent>(dlsym(library_, "OSMesaMakeCurrent"));
  g_get_proc = reinterpret_cast<GetProcAddress>(dlsym(library_, "OSMesaGetProcAddress"));
  if (!create_context || !make_current || !g_get_proc) {
    error_ = "libOSMesa lacks OSMesaCreateContextAttribs / OSMesaMakeCurrent / OSMesaGetProcAddress";
    return false;
  }
  const int attributes[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 0, kOsmesaStencilBits, 8,
                            kOsmesaAccumBits, 0, kOsmesaProfile, kOsmesaCoreProfile, kOsmesaMajor, 3,
                            kOsmesaMinor, 3, 0};
  context_ = create_context(attributes, nullptr);
  if (!context_) {
    error_ = "OSMesa refused an OpenGL 3.3 core context";
    return false;
  }
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  constexpr unsigned int kUnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE
  if (!make_current(context_, buffer_.data(), kUnsignedByte, width, height)) {
    error_ = "OSMesaMakeCurrent failed";
    return false;
  }
  if (const char* missing = load(&osmesaProc)) {
    error_ = std::string("OSMesa has no ") + missing;
    return false;
  }
  return true;
}

std::vector<std::uint8_t> OffscreenContext::readPixels() const {
  api.Finish();
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> out(buffer_.size());
  for (int y = 0; y < height_; ++y)
    std::memcpy(out.data() + static_cast<std::size_t>(y) * row,
                buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  return out;
}

}  // namespace tutrace::gl
