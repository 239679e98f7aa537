// Fills the GL function table from the context's proc-address function.
#include "gl/gl_api.h"

namespace tutrace::gl {

Api api;

const char* load(ProcLoader loader) {
  Api loaded;
#define TUTRACE_GL_LOAD(name, type)                                          \
  loaded.name = reinterpret_cast<type>(loader("gl" #name));                 \
  if (!loaded.name) return "gl" #name;
  TUTRACE_GL_FUNCTIONS(TUTRACE_GL_LOAD)
#undef TUTRACE_GL_LOAD
  api = loaded;
  return nullptr;
}

}  // namespace tutrace::gl
