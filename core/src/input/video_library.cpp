#include "input/video_library.h"

#include <dlfcn.h>

#include <mutex>
#include <string>

#include "tutrace/error.h"

namespace tutrace::detail {

namespace {

#define TUTRACE_TEXT(x) #x
#define TUTRACE_MAJOR(x) TUTRACE_TEXT(x)

// By soname, the major version being the ABI: the libraries the headers describe.
#if defined(__APPLE__)
#define TUTRACE_LIBRARY(name, major) "lib" name "." TUTRACE_MAJOR(major) ".dylib"
#else
#define TUTRACE_LIBRARY(name, major) "lib" name ".so." TUTRACE_MAJOR(major)
#endif
constexpr const char* kLibraries[] = {
    TUTRACE_LIBRARY("avutil", LIBAVUTIL_VERSION_MAJOR), TUTRACE_LIBRARY("swscale", LIBSWSCALE_VERSION_MAJOR),
    TUTRACE_LIBRARY("avcodec", LIBAVCODEC_VERSION_MAJOR), TUTRACE_LIBRARY("avformat", LIBAVFORMAT_VERSION_MAJOR)};

struct Loaded {
  VideoLibrary functions;
  std::string failure;  // empty once every function is found
};

Loaded load() {
  Loaded loaded;
  void* handles[std::size(kLibraries)];
  for (std::size_t i = 0; i < std::size(kLibraries); ++i) {
    // Kept open for the process: decoders may run on any thread at any time.
    handles[i] = dlopen(kLibraries[i], RTLD_NOW | RTLD_LOCAL);
    if (!handles[i]) {
      const char* why = dlerror();
      loaded.failure = std::string("cannot open ") + kLibraries[i] + (why ? std::string(": ") + why : std::string());
      return loaded;
    }
  }
  auto find = [&](const char* name) -> void* {
    for (void* handle : handles)
      if (void* symbol = dlsym(handle, name)) return symbol;
    if (loaded.failure.empty()) loaded.failure = std::string("no ") + name + " in FFmpeg's libraries";
    return nullptr;
  };
#define TUTRACE_VIDEO_FIND(name) loaded.functions.name = reinterpret_cast<decltype(&::name)>(find(#name));
  TUTRACE_VIDEO_FUNCTIONS(TUTRACE_VIDEO_FIND)
#undef TUTRACE_VIDEO_FIND
  return loaded;
}

}  // namespace

const VideoLibrary& videoLibrary(const std::string& path) {
  static const Loaded loaded = load();  // thread-safe, once
  if (!loaded.failure.empty())
    throw Error(ErrorKind::BadInput, "cannot read the video " + path + ": " + loaded.failure, path);
  return loaded.functions;
}

}  // namespace tutrace::detail
