#include "render/texture_target.hpp"

#include <cstring>
#include <string>

#include "core/io/errors.hpp"
#include "render/gl/gl_api.hpp"

namespace aeos::render {

TextureTarget::TextureTarget(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw OutputError("render target of " + std::to_string(width) + "x" + std::to_string(height) +
                      " pixels is outside 1..8192");
  GLint last_tex = 0, last_fbo = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &last_tex);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &last_fbo);
  glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(last_tex));
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(last_fbo));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &tex_);
    throw OutputError("the texture framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
}

TextureTarget::~TextureTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &tex_);
}

void TextureTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void TextureTarget::unbind() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void* TextureTarget::texture_id() const { return reinterpret_cast<void*>(static_cast<uintptr_t>(tex_)); }

std::vector<uint8_t> read_framebuffer_rgba(int width, int height) {
  std::vector<uint8_t> bottom_up(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<uint8_t> out(bottom_up.size());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(&out[static_cast<size_t>(y) * row], &bottom_up[static_cast<size_t>(height - 1 - y) * row], row);
  return out;
}

}  // namespace aeos::render
