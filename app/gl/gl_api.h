// OpenGL 3.3 core entry points as a table filled at run time, so the same code runs
// in a GLFW window (glfwGetProcAddress) and in an OSMesa context
// (OSMesaGetProcAddress) without linking libGL: Debian's libGL and libOSMesa export
// the same symbols and clash in one binary. Every GL call of the app, including the
// imgui OpenGL3 backend, goes through the gl* macros below.
#pragma once

#include <GL/glcorearb.h>

// GL 1.1 entry points have no PFN typedefs in glcorearb.h.
typedef void(APIENTRYP PFNGLBINDTEXTUREPROC)(GLenum target, GLuint texture);
typedef void(APIENTRYP PFNGLDELETETEXTURESPROC)(GLsizei n, const GLuint* textures);
typedef void(APIENTRYP PFNGLDRAWARRAYSPROC)(GLenum mode, GLint first, GLsizei count);
typedef void(APIENTRYP PFNGLDRAWELEMENTSPROC)(GLenum mode, GLsizei count, GLenum type, const void* indices);
typedef void(APIENTRYP PFNGLGENTEXTURESPROC)(GLsizei n, GLuint* textures);
typedef void(APIENTRYP PFNGLTEXSUBIMAGE2DPROC)(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                               GLsizei height, GLenum format, GLenum type, const void* pixels);

namespace tutrace::gl {

// X-macro list: (name without the gl prefix, PFN type).
#define TUTRACE_GL_FUNCTIONS(X)                                              \
  X(ActiveTexture, PFNGLACTIVETEXTUREPROC)                                   \
  X(AttachShader, PFNGLATTACHSHADERPROC)                                     \
  X(BindBuffer, PFNGLBINDBUFFERPROC)                                         \
  X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                               \
  X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                             \
  X(BindSampler, PFNGLBINDSAMPLERPROC)                                       \
  X(BindTexture, PFNGLBINDTEXTUREPROC)                                       \
  X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)                               \
  X(BlendEquation, PFNGLBLENDEQUATIONPROC)                                   \
  X(BlendEquationSeparate, PFNGLBLENDEQUATIONSEPARATEPROC)                   \
  X(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)                           \
  X(BufferData, PFNGLBUFFERDATAPROC)                                         \
  X(BufferSubData, PFNGLBUFFERSUBDATAPROC)                                   \
  X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                 \
  X(Clear, PFNGLCLEARPROC)                                                   \
  X(ClearColor, PFNGLCLEARCOLORPROC)                                         \
  X(CompileShader, PFNGLCOMPILESHADERPROC)                                   \
  X(CreateProgram, PFNGLCREATEPROGRAMPROC)                                   \
  X(CreateShader, PFNGLCREATESHADERPROC)                                     \
  X(DeleteBuffers, PFNGLDELETEBUFFERSPROC)                                   \
  X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                         \
  X(DeleteProgram, PFNGLDELETEPROGRAMPROC)                                   \
  X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                       \
  X(DeleteShader, PFNGLDELETESHADERPROC)                                     \
  X(DeleteTextures, PFNGLDELETETEXTURESPROC)                                 \
  X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                         \
  X(DetachShader, PFNGLDETACHSHADERPROC)                                     \
  X(Disable, PFNGLDISABLEPROC)                                               \
  X(DrawArrays, PFNGLDRAWARRAYSPROC)                                         \
  X(DrawElements, PFNGLDRAWELEMENTSPROC)                                     \
  X(DrawElementsBaseVertex, PFNGLDRAWELEMENTSBASEVERTEXPROC)                 \
  X(Enable, PFNGLENABLEPROC)                                                 \
  X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)               \
  X(Finish, PFNGLFINISHPROC)                                                 \
  X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)               \
  X(GenBuffers, PFNGLGENBUFFERSPROC)                                         \
  X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                               \
  X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                             \
  X(GenTextures, PFNGLGENTEXTURESPROC)                                       \
  X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                               \
  X(GetAttribLocation, PFNGLGETATTRIBLOCATIONPROC)                           \
  X(GetError, PFNGLGETERRORPROC)                                             \
  X(GetIntegerv, PFNGLGETINTEGERVPROC)                                       \
  X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                           \
  X(GetProgramiv, PFNGLGETPROGRAMIVPROC)                                     \
  X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                             \
  X(GetShaderiv, PFNGLGETSHADERIVPROC)                                       \
  X(GetString, PFNGLGETSTRINGPROC)                                           \
  X(GetStringi, PFNGLGETSTRINGIPROC)                                         \
  X(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                         \
  X(IsEnabled, PFNGLISENABLEDPROC)                                           \
  X(LinkProgram, PFNGLLINKPROGRAMPROC)                                       \
  X(PixelStorei, PFNGLPIXELSTOREIPROC)                                       \
  X(PolygonMode, PFNGLPOLYGONMODEPROC)                                       \
  X(ReadPixels, PFNGLREADPIXELSPROC)                                         \
  X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)                       \
  X(Scissor, PFNGLSCISSORPROC)                                               \
  X(ShaderSource, PFNGLSHADERSOURCEPROC)                                     \
  X(TexImage2D, PFNGLTEXIMAGE2DPROC)                                         \
  X(TexParameteri, PFNGLTEXPARAMETERIPROC)                                   \
  X(TexSubImage2D, PFNGLTEXSUBIMAGE2DPROC)                                   \
  X(Uniform1f, PFNGLUNIFORM1FPROC)                                           \
  X(Uniform1i, PFNGLUNIFORM1IPROC)                                           \
  X(Uniform2f, PFNGLUNIFORM2FPROC)                                           \
  X(Uniform4f, PFNGLUNIFORM4FPROC)                                           \
  X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                             \
  X(UseProgram, PFNGLUSEPROGRAMPROC)                                         \
  X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)                       \
  X(Viewport, PFNGLVIEWPORTPROC)

struct Api {
#define TUTRACE_GL_MEMBER(name, type) type name = nullptr;
  TUTRACE_GL_FUNCTIONS(TUTRACE_GL_MEMBER)
#undef TUTRACE_GL_MEMBER
};

// The table in use; filled by load() for the context current on this thread.
extern Api api;

using ProcLoader = void* (*)(const char* name);
// Fills the table through `loader`. Returns the first missing function's name, or
// nullptr when every entry point was found.
const char* load(ProcLoader loader);

}  // namespace tutrace::gl

// Route gl* calls through the table (the imgui backend is compiled against these).
#define TUTRACE_GL_ROUTE(name) (::tutrace::gl::api.name)
#define glActiveTexture TUTRACE_GL_ROUTE(ActiveTexture)
#define glAttachShader TUTRACE_GL_ROUTE(AttachShader)
#define glBindBuffer TUTRACE_GL_ROUTE(BindBuffer)
#define glBindFramebuffer TUTRACE_GL_ROUTE(BindFramebuffer)
#define glBindRenderbuffer TUTRACE_GL_ROUTE(BindRenderbuffer)
#define glBindSampler TUTRACE_GL_ROUTE(BindSampler)
#define glBindTexture TUTRACE_GL_ROUTE(BindTexture)
#define glBindVertexArray TUTRACE_GL_ROUTE(BindVertexArray)
#define glBlendEquation TUTRACE_GL_ROUTE(BlendEquation)
#define glBlendEquationSeparate TUTRACE_GL_ROUTE(BlendEquationSeparate)
#define glBlendFuncSeparate TUTRACE_GL_ROUTE(BlendFuncSeparate)
#define glBufferData TUTRACE_GL_ROUTE(BufferData)
#define glBufferSubData TUTRACE_GL_ROUTE(BufferSubData)
#define glCheckFramebufferStatus TUTRACE_GL_ROUTE(CheckFramebufferStatus)
#define glClear TUTRACE_GL_ROUTE(Clear)
#define glClearColor TUTRACE_GL_ROUTE(ClearColor)
#define glCompileShader TUTRACE_GL_ROUTE(CompileShader)
#define glCreateProgram TUTRACE_GL_ROUTE(CreateProgram)
#define glCreateShader TUTRACE_GL_ROUTE(CreateShader)
#define glDeleteBuffers TUTRACE_GL_ROUTE(DeleteBuffers)
#define glDeleteFramebuffers TUTRACE_GL_ROUTE(DeleteFramebuffers)
#define glDeleteProgram TUTRACE_GL_ROUTE(DeleteProgram)
#define glDeleteRenderbuffers TUTRACE_GL_ROUTE(DeleteRenderbuffers)
#define glDeleteShader TUTRACE_GL_ROUTE(DeleteShader)
#define glDeleteTextures TUTRACE_GL_ROUTE(DeleteTextures)
#define glDeleteVertexArrays TUTRACE_GL_ROUTE(DeleteVertexArrays)
#define glDetachShader TUTRACE_GL_ROUTE(DetachShader)
#define glDisable TUTRACE_GL_ROUTE(Disable)
#define glDrawArrays TUTRACE_GL_ROUTE(DrawArrays)
#define glDrawElements TUTRACE_GL_ROUTE(DrawElements)
#define glDrawElementsBaseVertex TUTRACE_GL_ROUTE(DrawElementsBaseVertex)
#define glEnable TUTRACE_GL_ROUTE(Enable)
#define glEnableVertexAttribArray TUTRACE_GL_ROUTE(EnableVertexAttribArray)
#define glFinish TUTRACE_GL_ROUTE(Finish)
#define glFramebufferRenderbuffer TUTRACE_GL_ROUTE(FramebufferRenderbuffer)
#define glGenBuffers TUTRACE_GL_ROUTE(GenBuffers)
#define glGenFramebuffers TUTRACE_GL_ROUTE(GenFramebuffers)
#define glGenRenderbuffers TUTRACE_GL_ROUTE(GenRenderbuffers)
#define glGenTextures TUTRACE_GL_ROUTE(GenTextures)
#define glGenVertexArrays TUTRACE_GL_ROUTE(GenVertexArrays)
#define glGetAttribLocation TUTRACE_GL_ROUTE(GetAttribLocation)
#define glGetError TUTRACE_GL_ROUTE(GetError)
#define glGetIntegerv TUTRACE_GL_ROUTE(GetIntegerv)
#define glGetProgramInfoLog TUTRACE_GL_ROUTE(GetProgramInfoLog)
#define glGetProgramiv TUTRACE_GL_ROUTE(GetProgramiv)
#define glGetShaderInfoLog TUTRACE_GL_ROUTE(GetShaderInfoLog)
#define glGetShaderiv TUTRACE_GL_ROUTE(GetShaderiv)
#define glGetString TUTRACE_GL_ROUTE(GetString)
#define glGetStringi TUTRACE_GL_ROUTE(GetStringi)
#define glGetUniformLocation TUTRACE_GL_ROUTE(GetUniformLocation)
#define glIsEnabled TUTRACE_GL_ROUTE(IsEnabled)
#define glLinkProgram TUTRACE_GL_ROUTE(LinkProgram)
#define glPixelStorei TUTRACE_GL_ROUTE(PixelStorei)
#define glPolygonMode TUTRACE_GL_ROUTE(PolygonMode)
#define glReadPixels TUTRACE_GL_ROUTE(ReadPixels)
#define glRenderbufferStorage TUTRACE_GL_ROUTE(RenderbufferStorage)
#define glScissor TUTRACE_GL_ROUTE(Scissor)
#define glShaderSource TUTRACE_GL_ROUTE(ShaderSource)
#define glTexImage2D TUTRACE_GL_ROUTE(TexImage2D)
#define glTexParameteri TUTRACE_GL_ROUTE(TexParameteri)
#define glTexSubImage2D TUTRACE_GL_ROUTE(TexSubImage2D)
#define glUniform1f TUTRACE_GL_ROUTE(Uniform1f)
#define glUniform1i TUTRACE_GL_ROUTE(Uniform1i)
#define glUniform2f TUTRACE_GL_ROUTE(Uniform2f)
#define glUniform4f TUTRACE_GL_ROUTE(Uniform4f)
#define glUniformMatrix4fv TUTRACE_GL_ROUTE(UniformMatrix4fv)
#define glUseProgram TUTRACE_GL_ROUTE(UseProgram)
#define glVertexAttribPointer TUTRACE_GL_ROUTE(VertexAttribPointer)
#define glViewport TUTRACE_GL_ROUTE(Viewport)
