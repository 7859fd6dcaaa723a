// A canvas: an ImGui context with the embedded font, drawing into the GL context that is current
// (an Offscreen, or a studio window). Each frame: begin_frame() gives a draw list covering the whole
// target, end_frame() renders it with ImGui's OpenGL 3 backend. Fixed delta time and no .ini file,
// so frames are reproducible.
#pragma once
#include <cstdint>
#include <vector>

struct ImDrawList;
struct ImFont;
struct ImGuiContext;

namespace aeos::render {

enum class FontSize { kSmall, kNormal, kLarge };

class Canvas {
 public:
  /// width x height in pixels; text sizes scale with frame_scale() (720 px high gives 15 px text).
  /// Needs a current GL 3.3 context with the function table loaded.
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Pixels per "design pixel": frame_scale(width, height). Line widths and margins scale with it.
  float scale() const { return scale_; }
  ImFont* font(FontSize s) const;
  float font_px(FontSize s) const;

  /// Starts a frame; returns the draw list to draw into (origin top-left, y down).
  ImDrawList* begin_frame();
  /// Clears the bound framebuffer to clear_rgb (sRGB hex) and renders the frame into it.
  void end_frame(uint32_t clear_rgb);
  /// Renders the frame into the rectangle of the bound framebuffer (target_w x target_h pixels)
  /// whose top-left pixel is (x0, y0), clearing only that rectangle: how the studio draws a scene
  /// straight into its window, with no texture to copy.
  void end_frame_at(int x0, int y0, int target_w, int target_h, uint32_t clear_rgb);

 private:
  int width_, height_;
  float scale_;
  ImGuiContext* ctx_ = nullptr;
  ImFont* fonts_[3] = {};
  float sizes_[3] = {};
};

/// An RGBA texture for ImGui images (nearest or linear filtering), owned by the current context.
class Texture {
 public:
  Texture(int width, int height, const uint8_t* rgba, bool linear);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  void* id() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  unsigned tex_ = 0;
  int width_, height_;
};

}  // namespace aeos::render
