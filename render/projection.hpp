// Where things land on screen. Two views: the world map (equirectangular, lon/lat linear) and the
// zoomed view that follows the satellite, drawn in the instance's strip frame (the weather grid's
// oblique equirectangular frame, core/weather/strip_frame.hpp): screen up is along track (the
// direction of flight), screen right is -cross (so the view is seen from above, not mirrored), and
// weather cells are axis-aligned squares. Pure functions, no GL: the tests use them to know which
// pixel must show what.
#pragma once
#include "core/geometry/frames.hpp"
#include "core/weather/strip_frame.hpp"

namespace aeos::render {

struct Px {
  float x = 0.0f, y = 0.0f;
};

struct Rect {
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
  float w() const { return x1 - x0; }
  float h() const { return y1 - y0; }
  Px center() const { return {0.5f * (x0 + x1), 0.5f * (y0 + y1)}; }
  bool contains(Px p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
};

/// Equirectangular world map filling `rect` (360 x 180 deg; the rect should be 2:1).
struct WorldProjection {
  Rect rect;
  Px to_px(const LatLon& p) const {
    return {rect.x0 + static_cast<float>((p.lon_deg + 180.0) / 360.0) * rect.w(),
            rect.y0 + static_cast<float>((90.0 - p.lat_deg) / 180.0) * rect.h()};
  }
};

/// Strip coordinates on the ground sphere (km along and across the orbit plane, radius R_E).
struct StripKm {
  double along = 0.0, cross = 0.0;
};

StripKm strip_km_of(const StripFrame& frame, const Vec3& p_ecef_km);
StripKm strip_km_of(const StripFrame& frame, const LatLon& p);
LatLon latlon_of(const StripFrame& frame, const StripKm& s);

/// The zoomed view: centred at `center`, km_per_px on the ground.
struct StripView {
  Rect rect;
  StripKm center;
  double km_per_px = 1.0;
  Px to_px(const StripKm& s) const {
    const Px c = rect.center();
    return {c.x - static_cast<float>((s.cross - center.cross) / km_per_px),
            c.y - static_cast<float>((s.along - center.along) / km_per_px)};
  }
  StripKm from_px(Px p) const {
    const Px c = rect.center();
    return {center.along - (p.y - c.y) * km_per_px, center.cross - (p.x - c.x) * km_per_px};
  }
  /// Along/cross bounds of the rect (along_min, along_max, cross_min, cross_max).
  double along_min() const { return center.along - 0.5 * rect.h() * km_per_px; }
  double along_max() const { return center.along + 0.5 * rect.h() * km_per_px; }
  double cross_min() const { return center.cross - 0.5 * rect.w() * km_per_px; }
  double cross_max() const { return center.cross + 0.5 * rect.w() * km_per_px; }
};

/// Pixels per design pixel of a frame: height / 720, except that a narrow frame (width < 1.25
/// height, such as one half of the studio's side-by-side view) is also held to width / 900, so
/// that the text still fits across it. Canvas and SceneLayout both use it.
float frame_scale(int width, int height);

/// The scene's panels for a frame of width x height pixels. Wide frames put the world map and the
/// legend right of the zoomed view; narrow ones put them under it.
struct SceneLayout {
  float scale = 1.0f;  ///< height / 720
  Rect hud, zoom, world, legend, timeline;
  static SceneLayout for_size(int width, int height);
  /// Zoom scale: the view shows about 1700 km across track and 1450 km along it, whichever is
  /// larger, so the whole field of regard (about 1270 km across) fits.
  double zoom_km_per_px() const;
};

}  // namespace aeos::render
