#include "core/geometry/frames.hpp"

#include <cmath>

#include "core/geometry/constants.hpp"

namespace aeos {

double earth_rotation_angle_rad(double t_s) { return kEarthRotationRadPerS * t_s; }

Mat3 dcm_ecef_from_eci(double t_s) {
  const double a = earth_rotation_angle_rad(t_s);
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, s, 0.0,  //
      -s, c, 0.0,  //
      0.0, 0.0, 1.0;
  return m;
}

Vec3 ecef_from_latlon_km(const LatLon& p, double radius_km) {
  const double lat = deg_to_rad(p.lat_deg), lon = deg_to_rad(p.lon_deg);
  return radius_km * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}

LatLon latlon_from_ecef(const Vec3& r_ecef) {
  const double rxy = std::hypot(r_ecef.x(), r_ecef.y());
  return {rad_to_deg(std::atan2(r_ecef.z(), rxy)), rad_to_deg(std::atan2(r_ecef.y(), r_ecef.x()))};
}

EnuAxes enu_axes_ecef(const LatLon& p) {
  const double lat = deg_to_rad(p.lat_deg), lon = deg_to_rad(p.lon_deg);
  const Vec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  const Vec3 east(-std::sin(lon), std::cos(lon), 0.0);
  return {east, up.cross(east), up};
}

double wrap_deg_180(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

}  // namespace aeos
