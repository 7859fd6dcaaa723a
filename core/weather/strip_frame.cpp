#include "core/weather/strip_frame.hpp"

#include <algorithm>
#include <cmath>

namespace aeos {

StripFrame strip_frame_for(const CircularOrbit& orbit, double mid_s) {
  const Mat3 m = dcm_ecef_from_eci(mid_s);
  const Vec3 pole = (m * orbit_normal_eci(orbit)).normalized();
  const Vec3 r = state_ecef(orbit, mid_s).r_km;
  const Vec3 x = (r - r.dot(pole) * pole).normalized();
  return {x, pole.cross(x), pole};
}

Eigen::Vector2d strip_coords_km(const StripFrame& f, const Vec3& p_ecef, double layer_radius_km) {
  const Vec3 u = p_ecef.normalized();
  const double along = std::atan2(u.dot(f.y_ref), u.dot(f.x_ref));
  const double cross = std::asin(std::clamp(u.dot(f.pole), -1.0, 1.0));
  return {along * layer_radius_km, cross * layer_radius_km};
}

Vec3 ecef_from_strip_km(const StripFrame& f, double along_km, double cross_km, double layer_radius_km) {
  const double a = along_km / layer_radius_km, c = cross_km / layer_radius_km;
  return layer_radius_km * (std::cos(c) * (std::cos(a) * f.x_ref + std::sin(a) * f.y_ref) + std::sin(c) * f.pole);
}

Vec3 pierce_layer_ecef(const Vec3& ground_ecef_km, const Vec3& sat_ecef_km, double layer_radius_km) {
  const Vec3 d = (sat_ecef_km - ground_ecef_km).normalized();
  const double pd = ground_ecef_km.dot(d);
  const double disc = pd * pd - ground_ecef_km.squaredNorm() + layer_radius_km * layer_radius_km;
  const double tau = -pd + std::sqrt(std::max(0.0, disc));
  return ground_ecef_km + tau * d;
}

}  // namespace aeos
