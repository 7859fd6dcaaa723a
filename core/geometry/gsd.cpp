#include "core/geometry/gsd.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/constants.hpp"

namespace aeos {

double slant_range_km(double altitude_km, double off_nadir_deg) {
  const double a = kEarthRadiusKm + altitude_km;
  const double g = deg_to_rad(off_nadir_deg);
  const double s = a * std::sin(g);
  const double disc = std::max(0.0, kEarthRadiusKm * kEarthRadiusKm - s * s);
  return a * std::cos(g) - std::sqrt(disc);
}

double incidence_angle_deg(double altitude_km, double off_nadir_deg) {
  const double ratio = (kEarthRadiusKm + altitude_km) / kEarthRadiusKm;
  return rad_to_deg(std::asin(std::clamp(ratio * std::sin(deg_to_rad(off_nadir_deg)), -1.0, 1.0)));
}

double gsd_cross_look_m(double gsd_nadir_m, double altitude_km, double off_nadir_deg) {
  return gsd_nadir_m * slant_range_km(altitude_km, off_nadir_deg) / altitude_km;
}

double gsd_along_look_m(double gsd_nadir_m, double altitude_km, double off_nadir_deg) {
  const double inc = deg_to_rad(incidence_angle_deg(altitude_km, off_nadir_deg));
  return gsd_cross_look_m(gsd_nadir_m, altitude_km, off_nadir_deg) / std::cos(inc);
}

double gsd_m(double gsd_nadir_m, double altitude_km, double off_nadir_deg) {
  return std::sqrt(gsd_along_look_m(gsd_nadir_m, altitude_km, off_nadir_deg) *
                   gsd_cross_look_m(gsd_nadir_m, altitude_km, off_nadir_deg));
}

double gsd_flat_earth_m(double gsd_nadir_m, double off_nadir_deg) {
  return gsd_nadir_m / std::pow(std::cos(deg_to_rad(off_nadir_deg)), 1.5);
}

}  // namespace aeos
