// A framebuffer whose colour buffer is a texture: a scene is rendered into it with its own Canvas,
// then shown as an image inside another ImGui context (the studio window), so the studio draws
// with exactly the headless frames' code. Needs a current GL 3.3 context with the table loaded.
#pragma once
#include <cstdint>
#include <vector>

namespace aeos::render {

class TextureTarget {
 public:
  TextureTarget(int width, int height);
  ~TextureTarget();
  TextureTarget(const TextureTarget&) = delete;
  TextureTarget& operator=(const TextureTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Makes this framebuffer the draw target (and sets the viewport).
  void bind() const;
  /// Back to the window's default framebuffer.
  static void unbind();
  /// The colour texture, as an ImTextureID (top row first when drawn with uv (0,1)-(1,0)).
  void* texture_id() const;

 private:
  int width_, height_;
  unsigned fbo_ = 0, tex_ = 0;
};

/// The pixels of the framebuffer bound for reading (the window's back buffer or a target), top
/// row first, after glFinish: width * height * 4 bytes of RGBA.
std::vector<uint8_t> read_framebuffer_rgba(int width, int height);

}  // namespace aeos::render
