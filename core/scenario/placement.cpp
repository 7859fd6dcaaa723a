#include "core/scenario/placement.hpp"

#include <cmath>

#include "core/geometry/constants.hpp"
#include "core/io/errors.hpp"

namespace aeos {

LatLon offset_from_track(const CircularOrbit& orbit, double t_s, double cross_km) {
  const OrbitState s = state_ecef(orbit, t_s);
  const Vec3 up = s.r_km.normalized();
  const Vec3 v_ground = (s.v_km_s - s.v_km_s.dot(up) * up).normalized();
  const Vec3 left = up.cross(v_ground);
  const double a = cross_km / kEarthRadiusKm;
  return latlon_from_ecef(std::cos(a) * up + std::sin(a) * left);
}

namespace {

double window_at_offset_s(const Scenario& s, double t_s, double cross_km) {
  const auto w = pass_window(s.orbit, offset_from_track(s.orbit, t_s, cross_km), s.agility, t_s, 300.0);
  return w ? w->duration_s() : 0.0;
}

}  // namespace

PlacementCalibration calibrate_placement(const Scenario& s) {
  const double mid = 0.5 * s.observation_period_s;
  PlacementCalibration c;
  c.max_window_s = window_at_offset_s(s, mid, 0.0);
  if (c.max_window_s < s.targets.window_min_s) {
    throw InputError("scenario '" + s.name + "': key 'targets.window_min_s': " +
                     std::to_string(s.targets.window_min_s) + " s is longer than the longest window (" +
                     std::to_string(c.max_window_s) + " s for a target under the ground track)");
  }
  // Beyond the horizon distance no window exists, so [0, horizon] brackets the offset.
  double lo = 0.0;
  double hi = kEarthRadiusKm * std::acos(kEarthRadiusKm / (kEarthRadiusKm + s.orbit.altitude_km));
  while (hi - lo > 1e-4) {
    const double mid_km = 0.5 * (lo + hi);
    (window_at_offset_s(s, mid, mid_km) >= s.targets.window_min_s ? lo : hi) = mid_km;
  }
  c.max_cross_track_km = lo;
  return c;
}

}  // namespace aeos
