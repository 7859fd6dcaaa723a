// Data files compiled into the binary (assets/), so `aeos` renders without any file at hand.
#pragma once
#include <string_view>

namespace aeos::render {

/// DejaVu Sans (assets/fonts/DejaVuSans.ttf, Bitstream Vera licence).
std::string_view font_ttf();
/// Natural Earth 1:50m land as TopoJSON (assets/coastlines/land-50m.json, world-atlas 2.0.2, ISC).
std::string_view land_topojson();

}  // namespace aeos::render
