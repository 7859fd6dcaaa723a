// The two providers' factories, for offscreen_factory.cpp only.
#pragma once
#include "render/offscreen.hpp"

namespace aeos::render {
std::unique_ptr<Offscreen> make_osmesa_offscreen(int width, int height);
std::unique_ptr<Offscreen> make_egl_offscreen(int width, int height);
}  // namespace aeos::render
