// The OSMesa offscreen context: core profile 3.3 (llvmpipe gives 4.5 here), rendering into our own
// framebuffer object; the OSMesa colour buffer is a minimal 1x1 one it requires to make current.
#include <GL/osmesa.h>

#include <vector>

#include "core/io/errors.hpp"
#include "render/gl/gl_api_load.hpp"
#include "render/offscreen_impl.hpp"

namespace aeos::render {

namespace {

class OsMesaOffscreen final : public Offscreen {
 public:
  OsMesaOffscreen(int w, int h) : Offscreen(w, h) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (ctx_ == nullptr) throw OutputError("OSMesa could not create an OpenGL 3.3 core context");
    buffer_.resize(4);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaDestroyContext(ctx_);
      throw OutputError("OSMesa could not make its context current");
    }
    const std::string missing =
        load_gl_functions([](const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); });
    if (!missing.empty()) {
      OSMesaDestroyContext(ctx_);
      throw OutputError("OSMesa does not provide " + missing);
    }
    init_framebuffer();
  }
  ~OsMesaOffscreen() override {
    destroy_framebuffer();
    OSMesaDestroyContext(ctx_);
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<Offscreen> make_osmesa_offscreen(int width, int height) {
  return std::make_unique<OsMesaOffscreen>(width, height);
}

}  // namespace aeos::render
