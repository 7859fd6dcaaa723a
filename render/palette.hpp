// The colours of every scene and chart, in one place. Based on the Okabe-Ito palette (Okabe & Ito
// 2008, "Color Universal Design"), which stays distinguishable under protanopia, deuteranopia and
// tritanopia; states that matter are also told apart by shape (filled, hollow, crossed), so no
// reading depends on hue alone. docs/rendering.md shows the table.
#pragma once
#include <cstdint>

namespace aeos::render {

/// 0xAABBGGRR as ImGui's ImU32 (IM_COL32 order), built from an sRGB hex colour and an alpha.
constexpr uint32_t rgb(uint32_t hex, uint8_t alpha = 255) {
  return (static_cast<uint32_t>(alpha) << 24) | ((hex & 0xFF) << 16) | (hex & 0xFF00) | ((hex >> 16) & 0xFF);
}

namespace okabe_ito {
inline constexpr uint32_t kBlack = 0x000000, kOrange = 0xE69F00, kSkyBlue = 0x56B4E9, kBluishGreen = 0x009E73,
                          kYellow = 0xF0E442, kBlue = 0x0072B2, kVermillion = 0xD55E00, kReddishPurple = 0xCC79A7;
}

/// Scene colours (sRGB hex; alpha where the element is translucent).
struct Palette {
  uint32_t background = 0x0B1A2A;   ///< ocean / empty panel
  uint32_t land = 0x33403A;
  uint32_t coastline = 0x8A9A90;
  uint32_t graticule = 0x20344A;
  uint32_t panel_frame = 0x5A6B7C;
  uint32_t text = 0xF2F2F2;
  uint32_t text_dim = 0xA8B3BD;
  uint32_t cloud = 0xFFFFFF;         ///< drawn at kCloudAlpha
  uint32_t turbulence = okabe_ito::kOrange;
  uint32_t track_flown = 0xFFFFFF;
  uint32_t track_coming = 0xFFFFFF;   ///< dashed
  uint32_t field_of_regard = okabe_ito::kSkyBlue;
  uint32_t satellite = 0xFFFFFF;
  uint32_t pointing = okabe_ito::kYellow;
  // Target states.
  uint32_t waiting = 0x8C96A0;       ///< grey, hollow
  uint32_t in_window = okabe_ito::kSkyBlue;   ///< hollow, thicker
  uint32_t scheduled = okabe_ito::kYellow;    ///< filled
  uint32_t useful = okabe_ito::kBluishGreen;  ///< filled
  uint32_t discarded = okabe_ito::kVermillion;  ///< filled, crossed
  uint32_t missed = okabe_ito::kReddishPurple;  ///< hollow, crossed
  uint32_t cursor = okabe_ito::kYellow;
};
inline constexpr uint8_t kCloudAlpha = 80;
inline constexpr uint8_t kTurbulenceAlpha = 70;

/// Series colours of charts, in order (Okabe-Ito without black, then repeats).
uint32_t series_color(int i);

}  // namespace aeos::render
