// Earth-centred frames: inertial (ECI, axes fixed in space, x towards the Greenwich meridian at the
// epoch t = 0) and Earth-fixed (ECEF, rotating about z at kEarthRotationRadPerS). Positions on the
// spherical Earth as latitude/longitude, and the local east/north/up axes at a point.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aeos {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct LatLon {
  double lat_deg = 0.0;  ///< geocentric latitude, [-90, 90]
  double lon_deg = 0.0;  ///< longitude, (-180, 180]
  bool operator==(const LatLon&) const = default;
};

/// Earth rotation angle (rad) at t_s: the angle from ECI x to ECEF x. Zero at the epoch by choice.
double earth_rotation_angle_rad(double t_s);

/// Rotation that takes ECI coordinates to ECEF coordinates at t_s.
Mat3 dcm_ecef_from_eci(double t_s);

/// Point on a sphere of the given radius (km) at a latitude/longitude, in ECEF (km).
Vec3 ecef_from_latlon_km(const LatLon& p, double radius_km);

/// Latitude/longitude of the direction of an ECEF vector (its length is ignored; must be non-zero).
LatLon latlon_from_ecef(const Vec3& r_ecef);

/// Unit vectors east, north and up at a latitude/longitude, in ECEF. East is undefined at the
/// poles; there it is taken along ECEF y so the result stays orthonormal.
struct EnuAxes {
  Vec3 east, north, up;
};
EnuAxes enu_axes_ecef(const LatLon& p);

/// Wraps an angle in degrees into (-180, 180].
double wrap_deg_180(double angle_deg);

}  // namespace aeos
