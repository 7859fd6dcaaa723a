// A headless OpenGL 3.3 core context with a framebuffer of a fixed size, behind one small interface
// with two implementations: OSMesa (the default; removed from Mesa 25.1) and EGL without a window
// (Mesa's surfaceless platform). Both render into a framebuffer object that read_rgba() reads back.
// Only offscreen_osmesa.cpp and offscreen_egl.cpp know the provider; everything else draws into
// "the current context".
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aeos::render {

enum class GlProvider { kOsMesa, kEgl };

/// "osmesa" or "egl"; throws InputError for anything else.
GlProvider parse_gl_provider(const std::string& name);
const char* gl_provider_name(GlProvider p);

/// An RGBA8 image, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  ///< width * height * 4 bytes
  const uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

class Offscreen {
 public:
  virtual ~Offscreen() = default;
  int width() const { return width_; }
  int height() const { return height_; }
  /// "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_description() const;
  /// Binds the framebuffer and sets the viewport (the context is already current).
  void bind() const;
  /// glFinish, then the framebuffer's pixels, top row first.
  Image read_rgba() const;
  void read_rgba(Image* out) const;

 protected:
  Offscreen(int width, int height) : width_(width), height_(height) {}
  /// Loads the GL table and creates the framebuffer; call once the context is current.
  void init_framebuffer();
  void destroy_framebuffer();

 private:
  int width_, height_;
  unsigned fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
};

/// Creates a context of the given provider and size (1..8192 each), makes it current and binds its
/// framebuffer. Throws OutputError with the reason when the provider cannot give a 3.3 core context.
std::unique_ptr<Offscreen> make_offscreen(GlProvider provider, int width, int height);

}  // namespace aeos::render
