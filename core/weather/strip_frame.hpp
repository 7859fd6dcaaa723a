// The grid frame of the weather layers: an oblique equirectangular grid whose "equator" is the
// great circle of the orbit plane (Earth-fixed, at mid-observation). Cells are squares in
// (along, cross) km on the layer's sphere; the observation strip stays within ~1000 km of that
// circle, where the cells' along-track side is stretched by < 1.3 % (1 / cos(cross / R)).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "core/geometry/frames.hpp"
#include "core/geometry/orbit.hpp"

namespace aeos {

struct StripFrame {
  Vec3 x_ref = Vec3::UnitX();  ///< along = 0, cross = 0 (ECEF unit vector)
  Vec3 y_ref = Vec3::UnitY();  ///< along = +90 deg of arc
  Vec3 pole = Vec3::UnitZ();   ///< cross = +90 deg of arc (x_ref x y_ref)
  bool operator==(const StripFrame&) const = default;
};

/// Frame aligned with the orbit plane at mid_s, centred below the satellite at mid_s.
StripFrame strip_frame_for(const CircularOrbit& orbit, double mid_s);

/// (along, cross) coordinates (km, on a sphere of layer_radius_km) of the direction of p_ecef.
Eigen::Vector2d strip_coords_km(const StripFrame& f, const Vec3& p_ecef, double layer_radius_km);

/// ECEF point (km) on the sphere of layer_radius_km at strip coordinates (along, cross) km.
Vec3 ecef_from_strip_km(const StripFrame& f, double along_km, double cross_km, double layer_radius_km);

/// Where the straight line from ground_ecef to sat_ecef crosses the sphere of layer_radius_km
/// (ground point below, satellite above the layer).
Vec3 pierce_layer_ecef(const Vec3& ground_ecef_km, const Vec3& sat_ecef_km, double layer_radius_km);

/// Index of a grid cell: cell (ix, iy) spans [ix, ix+1) x [iy, iy+1) in units of the cell size.
struct CellIndex {
  int64_t ix = 0, iy = 0;
  bool operator==(const CellIndex&) const = default;
};

}  // namespace aeos
