// The EGL offscreen context without any window or surface: Mesa's surfaceless platform, a 3.3 core
// context made current with EGL_NO_SURFACE, rendering into our framebuffer object. This path
// outlives OSMesa (removed in Mesa 25.1).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>

#include "core/io/errors.hpp"
#include "render/gl/gl_api_load.hpp"
#include "render/offscreen_impl.hpp"

namespace aeos::render {

namespace {

class EglOffscreen final : public Offscreen {
 public:
  EglOffscreen(int w, int h) : Offscreen(w, h) {
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client_ext == nullptr || std::strstr(client_ext, "EGL_MESA_platform_surfaceless") == nullptr)
      throw OutputError("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); try --gl osmesa");
    auto get_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) throw OutputError("EGL lacks eglGetPlatformDisplayEXT");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw OutputError("EGL could not initialise the surfaceless display");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL cannot bind the desktop OpenGL API");
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) fail("EGL could not create an OpenGL 3.3 core context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("EGL could not make its context current without a surface");
    const std::string missing =
        load_gl_functions([](const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); });
    if (!missing.empty()) fail("EGL does not provide " + missing);
    init_framebuffer();
  }
  ~EglOffscreen() override {
    destroy_framebuffer();
    release();
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    release();
    throw OutputError(what);
  }
  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
    display_ = EGL_NO_DISPLAY;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Offscreen> make_egl_offscreen(int width, int height) {
  return std::make_unique<EglOffscreen>(width, height);
}

}  // namespace aeos::render
