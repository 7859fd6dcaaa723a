#include "render/readback.hpp"

#include <cstring>

#include "render/gl/gl_api.hpp"

namespace aeos::render {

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
