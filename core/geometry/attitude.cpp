#include "core/geometry/attitude.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/constants.hpp"

namespace aeos {

OrbitalFrame orbital_frame(const OrbitState& sat_eci) {
  const Vec3 z = -sat_eci.r_km.normalized();
  // For a circular orbit v is perpendicular to r; projecting keeps the frame exact anyway.
  const Vec3 x = (sat_eci.v_km_s - sat_eci.v_km_s.dot(z) * z).normalized();
  return {x, z.cross(x), z};
}

Vec3 boresight_orbital(double roll_deg, double pitch_deg) {
  const double th = deg_to_rad(roll_deg), ph = deg_to_rad(pitch_deg);
  return {std::sin(ph), -std::sin(th) * std::cos(ph), std::cos(th) * std::cos(ph)};
}

double off_nadir_deg_from_roll_pitch(double roll_deg, double pitch_deg) {
  const double c = std::cos(deg_to_rad(roll_deg)) * std::cos(deg_to_rad(pitch_deg));
  return rad_to_deg(std::acos(std::clamp(c, -1.0, 1.0)));
}

LookGeometry look_at(const OrbitState& sat_eci, const Vec3& target_eci_km, const Vec3& target_north_eci) {
  const OrbitalFrame o = orbital_frame(sat_eci);
  const Vec3 los_eci = target_eci_km - sat_eci.r_km;
  const double range_km = los_eci.norm();
  const Vec3 l_eci = los_eci / range_km;
  const Vec3 l(l_eci.dot(o.x), l_eci.dot(o.y), l_eci.dot(o.z));  // in the orbital frame

  const double pitch = std::asin(std::clamp(l.x(), -1.0, 1.0));
  const double roll = std::atan2(-l.y(), l.z());

  // Body axes after roll and pitch, R = Rx(roll) Ry(pitch), expressed in the orbital frame.
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const Vec3 x_b(cp, sr * sp, -cr * sp);
  const Vec3 y_b(0.0, cr, sr);
  const Vec3 n(target_north_eci.dot(o.x), target_north_eci.dot(o.y), target_north_eci.dot(o.z));
  const Vec3 n_perp = n - n.dot(l) * l;  // north as the camera sees it, in the image plane
  double yaw = rad_to_deg(std::atan2(n_perp.dot(y_b), n_perp.dot(x_b)));
  yaw -= 90.0 * std::round(yaw / 90.0);
  if (yaw <= -45.0) yaw += 90.0;

  const Vec3 up = target_eci_km.normalized();
  LookGeometry g;
  g.attitude = {rad_to_deg(roll), rad_to_deg(pitch), yaw};
  g.off_nadir_deg = rad_to_deg(std::acos(std::clamp(l.z(), -1.0, 1.0)));
  g.elevation_deg = rad_to_deg(std::asin(std::clamp(-l_eci.dot(up), -1.0, 1.0)));
  g.slant_range_km = range_km;
  return g;
}

}  // namespace aeos
