// The OpenGL 3.3 core functions that render/ uses, as a table of pointers filled at run time from
// whatever context provider is in use (OSMesa, EGL, GLFW). render/ therefore links no GL library
// at all: the same object files serve the headless `aeos` (OSMesa/EGL) and a windowed studio
// (libGL), which NOTES.md says must never be linked together.
//
// This header is also force-included (-include) into Debian's imgui_impl_opengl3.cpp, compiled with
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM: the macros below turn its gl* calls into table calls.
// Never include <GL/gl.h> in a file that includes this one.
#pragma once
#include <GL/glcorearb.h>

#define AEOS_GL_FUNCTIONS(X)                                                                          \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture) X(PFNGLATTACHSHADERPROC, AttachShader)                     \
  X(PFNGLBINDBUFFERPROC, BindBuffer) X(PFNGLBINDSAMPLERPROC, BindSampler)                             \
  X(PFNGLBINDTEXTUREPROC, BindTexture) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                   \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation) X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate)   \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate) X(PFNGLBUFFERDATAPROC, BufferData)                 \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData) X(PFNGLCOMPILESHADERPROC, CompileShader)                   \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram) X(PFNGLCREATESHADERPROC, CreateShader)                     \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                   \
  X(PFNGLDELETESHADERPROC, DeleteShader) X(PFNGLDELETETEXTURESPROC, DeleteTextures)                   \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) X(PFNGLDETACHSHADERPROC, DetachShader)           \
  X(PFNGLDISABLEPROC, Disable) X(PFNGLDRAWELEMENTSPROC, DrawElements)                                 \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex) X(PFNGLENABLEPROC, Enable)               \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) X(PFNGLGENBUFFERSPROC, GenBuffers)     \
  X(PFNGLGENTEXTURESPROC, GenTextures) X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                   \
  X(PFNGLGETATTRIBLOCATIONPROC, GetAttribLocation) X(PFNGLGETINTEGERVPROC, GetIntegerv)               \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) X(PFNGLGETPROGRAMIVPROC, GetProgramiv)             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) X(PFNGLGETSHADERIVPROC, GetShaderiv)                 \
  X(PFNGLGETSTRINGPROC, GetString) X(PFNGLGETSTRINGIPROC, GetStringi)                                 \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) X(PFNGLISENABLEDPROC, IsEnabled)                 \
  X(PFNGLLINKPROGRAMPROC, LinkProgram) X(PFNGLPIXELSTOREIPROC, PixelStorei)                           \
  X(PFNGLPOLYGONMODEPROC, PolygonMode) X(PFNGLSCISSORPROC, Scissor)                                   \
  X(PFNGLSHADERSOURCEPROC, ShaderSource) X(PFNGLTEXIMAGE2DPROC, TexImage2D)                           \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D) X(PFNGLTEXPARAMETERIPROC, TexParameteri)                   \
  X(PFNGLUNIFORM1IPROC, Uniform1i) X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram) X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)             \
  X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLCLEARCOLORPROC, ClearColor) X(PFNGLCLEARPROC, Clear)          \
  X(PFNGLFINISHPROC, Finish) X(PFNGLREADPIXELSPROC, ReadPixels) X(PFNGLGETERRORPROC, GetError)        \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)           \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                                  \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                                        \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                          \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers) X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)       \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                                                \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)

struct AeosGlApi {
#define AEOS_GL_MEMBER(type, name) type name = nullptr;
  AEOS_GL_FUNCTIONS(AEOS_GL_MEMBER)
#undef AEOS_GL_MEMBER
};
extern AeosGlApi aeos_gl;

#define glActiveTexture aeos_gl.ActiveTexture
#define glAttachShader aeos_gl.AttachShader
#define glBindBuffer aeos_gl.BindBuffer
#define glBindSampler aeos_gl.BindSampler
#define glBindTexture aeos_gl.BindTexture
#define glBindVertexArray aeos_gl.BindVertexArray
#define glBlendEquation aeos_gl.BlendEquation
#define glBlendEquationSeparate aeos_gl.BlendEquationSeparate
#define glBlendFuncSeparate aeos_gl.BlendFuncSeparate
#define glBufferData aeos_gl.BufferData
#define glBufferSubData aeos_gl.BufferSubData
#define glCompileShader aeos_gl.CompileShader
#define glCreateProgram aeos_gl.CreateProgram
#define glCreateShader aeos_gl.CreateShader
#define glDeleteBuffers aeos_gl.DeleteBuffers
#define glDeleteProgram aeos_gl.DeleteProgram
#define glDeleteShader aeos_gl.DeleteShader
#define glDeleteTextures aeos_gl.DeleteTextures
#define glDeleteVertexArrays aeos_gl.DeleteVertexArrays
#define glDetachShader aeos_gl.DetachShader
#define glDisable aeos_gl.Disable
#define glDrawElements aeos_gl.DrawElements
#define glDrawElementsBaseVertex aeos_gl.DrawElementsBaseVertex
#define glEnable aeos_gl.Enable
#define glEnableVertexAttribArray aeos_gl.EnableVertexAttribArray
#define glGenBuffers aeos_gl.GenBuffers
#define glGenTextures aeos_gl.GenTextures
#define glGenVertexArrays aeos_gl.GenVertexArrays
#define glGetAttribLocation aeos_gl.GetAttribLocation
#define glGetIntegerv aeos_gl.GetIntegerv
#define glGetProgramInfoLog aeos_gl.GetProgramInfoLog
#define glGetProgramiv aeos_gl.GetProgramiv
#define glGetShaderInfoLog aeos_gl.GetShaderInfoLog
#define glGetShaderiv aeos_gl.GetShaderiv
#define glGetString aeos_gl.GetString
#define glGetStringi aeos_gl.GetStringi
#define glGetUniformLocation aeos_gl.GetUniformLocation
#define glIsEnabled aeos_gl.IsEnabled
#define glLinkProgram aeos_gl.LinkProgram
#define glPixelStorei aeos_gl.PixelStorei
#define glPolygonMode aeos_gl.PolygonMode
#define glScissor aeos_gl.Scissor
#define glShaderSource aeos_gl.ShaderSource
#define glTexImage2D aeos_gl.TexImage2D
#define glTexSubImage2D aeos_gl.TexSubImage2D
#define glTexParameteri aeos_gl.TexParameteri
#define glUniform1i aeos_gl.Uniform1i
#define glUniformMatrix4fv aeos_gl.UniformMatrix4fv
#define glUseProgram aeos_gl.UseProgram
#define glVertexAttribPointer aeos_gl.VertexAttribPointer
#define glViewport aeos_gl.Viewport
#define glClearColor aeos_gl.ClearColor
#define glClear aeos_gl.Clear
#define glFinish aeos_gl.Finish
#define glReadPixels aeos_gl.ReadPixels
#define glGetError aeos_gl.GetError
#define glGenFramebuffers aeos_gl.GenFramebuffers
#define glBindFramebuffer aeos_gl.BindFramebuffer
#define glDeleteFramebuffers aeos_gl.DeleteFramebuffers
#define glFramebufferRenderbuffer aeos_gl.FramebufferRenderbuffer
#define glCheckFramebufferStatus aeos_gl.CheckFramebufferStatus
#define glGenRenderbuffers aeos_gl.GenRenderbuffers
#define glBindRenderbuffer aeos_gl.BindRenderbuffer
#define glDeleteRenderbuffers aeos_gl.DeleteRenderbuffers
#define glRenderbufferStorage aeos_gl.RenderbufferStorage
