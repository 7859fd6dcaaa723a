// Small drawing helpers shared by the scene and the charts (ImGui draw lists).
#pragma once
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "render/palette.hpp"
#include "render/projection.hpp"

namespace aeos::render {

inline ImVec2 iv(Px p) { return {p.x, p.y}; }

enum class Align { kLeft, kCenter, kRight };

/// Draws text with its top edge at y, aligned horizontally on x; returns its size.
inline ImVec2 draw_text(ImDrawList* dl, ImFont* font, float px, float x, float y, uint32_t col, const std::string& s,
                        Align a = Align::kLeft) {
  const ImVec2 sz = font->CalcTextSizeA(px, 1e9f, 0.0f, s.c_str());
  const float x0 = a == Align::kLeft ? x : a == Align::kCenter ? x - 0.5f * sz.x : x - sz.x;
  dl->AddText(font, px, ImVec2(std::round(x0), std::round(y)), col, s.c_str());
  return sz;
}

/// A dashed line: dash and gap lengths in pixels.
inline void draw_dashed(ImDrawList* dl, ImVec2 a, ImVec2 b, uint32_t col, float thickness, float dash, float gap) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 0.0f) return;
  const float ux = dx / len, uy = dy / len;
  for (float s = 0.0f; s < len; s += dash + gap) {
    const float e = std::min(len, s + dash);
    dl->AddLine(ImVec2(a.x + ux * s, a.y + uy * s), ImVec2(a.x + ux * e, a.y + uy * e), col, thickness);
  }
}

inline std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace aeos::render
