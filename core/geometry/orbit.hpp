// Circular Keplerian orbit around the spherical, rotating Earth: state in ECI and ECEF at any time,
// sub-satellite point and ground track. No perturbations: over one pass (< 1 h) J2 moves the node
// by < 0.05 deg, far below the 5 km target size at these scales.
#pragma once
#include <vector>

#include "core/geometry/frames.hpp"

namespace aeos {

struct CircularOrbit {
  double altitude_km = 600.0;        ///< above the spherical Earth (Table I: h_sat)
  double inclination_deg = 98.6;     ///< Table I: zeta
  double raan_deg = 0.0;             ///< right ascension of the ascending node, in ECI at the epoch
  double arg_latitude0_deg = 0.0;    ///< argument of latitude at t = 0 (angle from the node)
  bool operator==(const CircularOrbit&) const = default;
};

struct OrbitState {
  Vec3 r_km;     ///< position
  Vec3 v_km_s;   ///< velocity (in the frame the state is expressed in)
};

/// Orbit radius a = R_E + h (km).
double orbit_radius_km(double altitude_km);
/// Mean motion n = sqrt(mu / a^3) (rad/s).
double mean_motion_rad_s(double altitude_km);
/// Orbital period 2 pi / n (s).
double orbit_period_s(double altitude_km);
/// Inertial ground speed of the sub-satellite point, n * R_E (km/s), ignoring Earth rotation.
double ground_speed_km_s(double altitude_km);

/// Position and inertial velocity in ECI at t_s.
OrbitState state_eci(const CircularOrbit& orbit, double t_s);
/// Position and velocity relative to the rotating Earth, in ECEF, at t_s.
OrbitState state_ecef(const CircularOrbit& orbit, double t_s);
/// Unit orbit normal r x v in ECI (constant for this model).
Vec3 orbit_normal_eci(const CircularOrbit& orbit);

/// Point on the ground directly below the satellite at t_s.
LatLon subsatellite_point(const CircularOrbit& orbit, double t_s);

/// Sub-satellite points from t0_s to t1_s every step_s (both ends included). step_s > 0.
std::vector<LatLon> ground_track(const CircularOrbit& orbit, double t0_s, double t1_s, double step_s);

}  // namespace aeos
