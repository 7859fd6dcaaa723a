#include "core/scenario/scenario.hpp"

#include <cmath>
#include <sstream>

namespace aeos {

namespace {

struct Check {
  std::optional<std::string> error;

  // lo/hi inclusive unless the *_open flag is set.
  void range(const char* key, double v, double lo, double hi, bool lo_open, bool hi_open, const char* meaning) {
    if (error) return;
    std::ostringstream ss;
    ss.precision(10);
    if (!std::isfinite(v)) {
      ss << "key '" << key << "': " << v << " is not a finite number";
    } else if ((lo_open ? v <= lo : v < lo) || (hi_open ? v >= hi : v > hi)) {
      ss << "key '" << key << "': " << v << " is outside " << (lo_open ? "(" : "[") << lo << ", " << hi
         << (hi_open ? ")" : "]") << " (" << meaning << ")";
    } else {
      return;
    }
    error = ss.str();
  }
  void rule(bool ok, const std::string& message) {
    if (!error && !ok) error = message;
  }
};

}  // namespace

std::optional<std::string> find_error_in_scenario(const Scenario& s) {
  Check c;
  c.rule(!s.name.empty(), "key 'name': must not be empty");
  c.range("orbit.altitude_km", s.orbit.altitude_km, 150.0, 2000.0, false, false, "km, a low Earth orbit");
  c.range("orbit.inclination_deg", s.orbit.inclination_deg, 0.0, 180.0, false, false, "deg");
  c.range("orbit.raan_deg", s.orbit.raan_deg, -360.0, 360.0, false, false, "deg");
  c.range("orbit.arg_latitude0_deg", s.orbit.arg_latitude0_deg, -360.0, 360.0, false, false, "deg");
  c.range("observation_period_s", s.observation_period_s, 0.0, 0.9 * orbit_period_s(s.orbit.altitude_km), true,
          false, "s, positive and at most 0.9 orbits so that each target has one pass");
  c.range("targets.side_km", s.targets.side_km, 0.0, 100.0, true, false, "km");
  c.range("targets.observation_duration_s", s.targets.observation_duration_s, 0.0, 60.0, true, false, "s");
  c.range("targets.candidates_per_window", s.targets.candidates_per_window, 1, 64, false, false, "count K");
  c.range("targets.window_min_s", s.targets.window_min_s, 0.0, 600.0, false, false, "s");
  c.rule(s.targets.window_min_s >= s.targets.observation_duration_s,
         "key 'targets.window_min_s': must be at least targets.observation_duration_s");
  c.range("agility.roll_max_deg", s.agility.roll_max_deg, 0.0, 90.0, true, true, "deg");
  c.range("agility.pitch_max_deg", s.agility.pitch_max_deg, 0.0, 90.0, true, true, "deg");
  c.range("agility.yaw_max_deg", s.agility.yaw_max_deg, 0.0, 180.0, true, false, "deg");
  c.range("agility.off_nadir_max_deg", s.agility.off_nadir_max_deg, 0.0, 90.0, true, false, "deg");
  c.range("imaging.gsd_nadir_m", s.imaging.gsd_nadir_m, 0.0, 1000.0, true, false, "m/pixel");
  c.range("imaging.delta_max", s.imaging.delta_max, 0.0, 1.0, true, false, "fraction");
  c.range("clouds.altitude_km", s.clouds.altitude_km, 0.0, 0.5 * s.orbit.altitude_km, true, false,
          "km, above the ground and well below the satellite");
  c.range("clouds.cell_km", s.clouds.cell_km, 0.0, 100.0, true, false, "km");
  c.range("clouds.p_clouds", s.clouds.p_clouds, 0.0, 1.0, false, false, "fraction of cloudy cells");
  c.range("clouds.cluster_km", s.clouds.cluster_km, s.clouds.cell_km, 1000.0, false, false,
          "km, at least one cell");
  c.range("turbulence.altitude_km", s.turbulence.altitude_km, 0.0, 0.5 * s.orbit.altitude_km, true, false,
          "km, above the ground and well below the satellite");
  c.range("turbulence.cell_km", s.turbulence.cell_km, 0.0, 1000.0, true, false, "km");
  c.range("turbulence.p_cn2", s.turbulence.p_cn2, 0.0, 1.0, false, false, "fraction of cells above cn2_max");
  c.range("turbulence.cn2_max", s.turbulence.cn2_max, 0.0, 1e-10, true, false, "m^-2/3");
  return c.error;
}

}  // namespace aeos
