// Ground targets: squares of side l_target centred at a latitude/longitude, edges along north/east.
#pragma once
#include <array>

#include "core/geometry/constants.hpp"
#include "core/geometry/frames.hpp"

namespace aeos {

/// Corners of the target square on the spherical Earth, in ECEF (km), counter-clockwise seen from
/// above: south-west, south-east, north-east, north-west. The square is laid on the tangent plane
/// and projected radially (at 5 km the difference from a spherical square is < 1 mm).
inline std::array<Vec3, 4> target_corners_ecef_km(const LatLon& center, double side_km) {
  const EnuAxes a = enu_axes_ecef(center);
  const Vec3 c = a.up * kEarthRadiusKm;
  const double h = 0.5 * side_km;
  std::array<Vec3, 4> out = {c - h * a.east - h * a.north, c + h * a.east - h * a.north,
                             c + h * a.east + h * a.north, c - h * a.east + h * a.north};
  for (Vec3& p : out) p = p.normalized() * kEarthRadiusKm;
  return out;
}

}  // namespace aeos
