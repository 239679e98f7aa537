// The imgui 1.86 OpenGL3 renderer backend, compiled from the Debian package's
// examples/backends against our run-time GL table (IMGUI_IMPL_OPENGL_LOADER_CUSTOM):
// the copy inside libimgui.a loads GL through libGL/GLX, which gives a blank image
// or a crash under OSMesa. GL_VERSION_3_2/3_3 keep VtxOffset and samplers enabled.
#include "gl/gl_api.h"

#ifndef GL_VERSION_3_2
#define GL_VERSION_3_2 1
#endif
#ifndef GL_VERSION_3_3
#define GL_VERSION_3_3 1
#endif
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM

#include IMGUI_OPENGL3_BACKEND_SOURCE
