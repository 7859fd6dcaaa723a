#include "core/geometry/orbit.hpp"

#include <cmath>

#include "core/geometry/constants.hpp"

namespace aeos {

double orbit_radius_km(double altitude_km) { return kEarthRadiusKm + altitude_km; }

double mean_motion_rad_s(double altitude_km) {
  const double a = orbit_radius_km(altitude_km);
  return std::sqrt(kEarthMuKm3PerS2 / (a * a * a));
}

double orbit_period_s(double altitude_km) { return 2.0 * kPi / mean_motion_rad_s(altitude_km); }

double ground_speed_km_s(double altitude_km) { return mean_motion_rad_s(altitude_km) * kEarthRadiusKm; }

OrbitState state_eci(const CircularOrbit& orbit, double t_s) {
  const double a = orbit_radius_km(orbit.altitude_km);
  const double n = mean_motion_rad_s(orbit.altitude_km);
  const double u = deg_to_rad(orbit.arg_latitude0_deg) + n * t_s;
  const double raan = deg_to_rad(orbit.raan_deg), inc = deg_to_rad(orbit.inclination_deg);
  const double cu = std::cos(u), su = std::sin(u);
  const double cO = std::cos(raan), sO = std::sin(raan);
  const double ci = std::cos(inc), si = std::sin(inc);
  // Perifocal-to-ECI rotation applied to (cos u, sin u, 0) and its derivative.
  const Vec3 p(cO * cu - sO * su * ci, sO * cu + cO * su * ci, su * si);
  const Vec3 dp(-cO * su - sO * cu * ci, -sO * su + cO * cu * ci, cu * si);
  return {a * p, a * n * dp};
}

OrbitState state_ecef(const CircularOrbit& orbit, double t_s) {
  const OrbitState s = state_eci(orbit, t_s);
  const Mat3 m = dcm_ecef_from_eci(t_s);
  const Vec3 r = m * s.r_km;
  const Vec3 omega(0.0, 0.0, kEarthRotationRadPerS);
  // Transport theorem: velocity seen from the rotating frame.
  return {r, m * s.v_km_s - omega.cross(r)};
}

Vec3 orbit_normal_eci(const CircularOrbit& orbit) {
  const OrbitState s = state_eci(orbit, 0.0);
  return s.r_km.cross(s.v_km_s).normalized();
}

LatLon subsatellite_point(const CircularOrbit& orbit, double t_s) {
  return latlon_from_ecef(state_ecef(orbit, t_s).r_km);
}

std::vector<LatLon> ground_track(const CircularOrbit& orbit, double t0_s, double t1_s, double step_s) {
  std::vector<LatLon> track;
  if (!(step_s > 0.0) || t1_s < t0_s) return track;
  const auto steps = static_cast<long>(std::floor((t1_s - t0_s) / step_s));
  track.reserve(static_cast<size_t>(steps) + 2);
  for (long k = 0; k <= steps; ++k) track.push_back(subsatellite_point(orbit, t0_s + k * step_s));
  if (t0_s + steps * step_s < t1_s) track.push_back(subsatellite_point(orbit, t1_s));
  return track;
}

}  // namespace aeos
