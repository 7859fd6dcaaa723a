// Reading back what was drawn into the bound framebuffer (the studio's screenshots).
#pragma once
#include <cstdint>
#include <vector>

namespace aeos::render {

/// The pixels of the framebuffer bound for reading (e.g. a window's back buffer), top row first,
/// after glFinish: width * height * 4 bytes of RGBA.
std::vector<uint8_t> read_framebuffer_rgba(int width, int height);

}  // namespace aeos::render
