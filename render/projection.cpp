#include "render/projection.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/constants.hpp"

namespace aeos::render {

StripKm strip_km_of(const StripFrame& frame, const Vec3& p_ecef_km) {
  const Eigen::Vector2d s = strip_coords_km(frame, p_ecef_km, kEarthRadiusKm);
  return {s.x(), s.y()};
}

StripKm strip_km_of(const StripFrame& frame, const LatLon& p) {
  return strip_km_of(frame, ecef_from_latlon_km(p, kEarthRadiusKm));
}

LatLon latlon_of(const StripFrame& frame, const StripKm& s) {
  return latlon_from_ecef(ecef_from_strip_km(frame, s.along, s.cross, kEarthRadiusKm));
}

float frame_scale(int width, int height) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  return w < 1.25f * h ? std::min(h / 720.0f, w / 900.0f) : h / 720.0f;
}

SceneLayout SceneLayout::for_size(int width, int height) {
  SceneLayout l;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float s = frame_scale(width, height);
  l.scale = s;
  const float pad = 8.0f * s;
  l.hud = {0.0f, 0.0f, w, 34.0f * s};
  l.timeline = {pad, h - 0.25f * h, w - pad, h - pad};
  if (w < 1.25f * h) {  // narrow: zoomed view on top, world map and legend side by side under it
    const float below = std::max(150.0f * s, 0.24f * h);
    l.zoom = {pad, l.hud.y1 + pad, w - pad, l.timeline.y0 - 2.0f * pad - below};
    const float wh = std::min(0.5f * (0.5f * (w - 3.0f * pad)) * 1.0f, below);
    l.world = {pad, l.zoom.y1 + pad, pad + 2.0f * wh, l.zoom.y1 + pad + wh};
    l.legend = {l.world.x1 + pad, l.world.y0, w - pad, l.timeline.y0 - pad};
    return l;
  }
  l.zoom = {pad, l.hud.y1 + pad, pad + std::round(0.56f * w), l.timeline.y0 - pad};
  const float wx0 = l.zoom.x1 + pad, wx1 = w - pad;
  const float wh = std::min((wx1 - wx0) / 2.0f, l.zoom.h() * 0.62f);
  l.world = {wx0, l.zoom.y0, wx0 + 2.0f * wh, l.zoom.y0 + wh};
  l.legend = {wx0, l.world.y1 + pad, wx1, l.zoom.y1};
  return l;
}

double SceneLayout::zoom_km_per_px() const {
  return std::max(1700.0 / static_cast<double>(zoom.w()), 1450.0 / static_cast<double>(zoom.h()));
}

}  // namespace aeos::render
