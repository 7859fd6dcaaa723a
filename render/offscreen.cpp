// The provider-independent half of the offscreen context: the framebuffer object and read-back.
#include "render/offscreen.hpp"

#include <cstring>

#include "core/io/errors.hpp"
#include "render/gl/gl_api.hpp"

namespace aeos::render {

GlProvider parse_gl_provider(const std::string& name) {
  if (name == "osmesa") return GlProvider::kOsMesa;
  if (name == "egl") return GlProvider::kEgl;
  throw InputError("--gl '" + name + "': expected 'osmesa' or 'egl'");
}

const char* gl_provider_name(GlProvider p) { return p == GlProvider::kOsMesa ? "osmesa" : "egl"; }

std::string Offscreen::gl_description() const {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return str(GL_VERSION) + " / " + str(GL_RENDERER);
}

void Offscreen::init_framebuffer() {
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glGenRenderbuffers(1, &depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw OutputError("offscreen framebuffer of " + std::to_string(width_) + "x" + std::to_string(height_) +
                      " is incomplete (status " + std::to_string(status) + ")");
  bind();
}

void Offscreen::destroy_framebuffer() {
  if (fbo_ == 0) return;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(1, &color_rb_);
  glDeleteRenderbuffers(1, &depth_rb_);
  glDeleteFramebuffers(1, &fbo_);
  fbo_ = 0;
}

void Offscreen::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

Image Offscreen::read_rgba() const {
  Image img;
  read_rgba(&img);
  return img;
}

void Offscreen::read_rgba(Image* out) const {
  out->width = width_;
  out->height = height_;
  const size_t row = static_cast<size_t>(width_) * 4;
  out->rgba.resize(row * static_cast<size_t>(height_));
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out->rgba.data());
  // GL's rows run bottom to top; images here run top to bottom.
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    uint8_t* a = &out->rgba[static_cast<size_t>(y) * row];
    uint8_t* b = &out->rgba[static_cast<size_t>(height_ - 1 - y) * row];
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace aeos::render
