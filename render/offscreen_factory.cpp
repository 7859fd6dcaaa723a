// make_offscreen: picks the provider. Lives in the library `aeos_render_offscreen`, which links
// OSMesa and EGL; aeos_render itself links no GL library.
#include "core/io/errors.hpp"
#include "render/offscreen_impl.hpp"

namespace aeos::render {

std::unique_ptr<Offscreen> make_offscreen(GlProvider provider, int width, int height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw InputError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is out of range (1..8192 each)");
  return provider == GlProvider::kOsMesa ? make_osmesa_offscreen(width, height) : make_egl_offscreen(width, height);
}

}  // namespace aeos::render
