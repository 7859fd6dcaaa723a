// Physical constants of the spherical, rotating Earth used everywhere in the model.
// One place, so that docs/model.md and the code cannot disagree.
#pragma once

namespace aeos {

/// Mean Earth radius R1 of the IUGG (km): the sphere that best matches the ellipsoid's volume.
inline constexpr double kEarthRadiusKm = 6371.0088;
/// Standard gravitational parameter of the Earth (km^3/s^2), EGM96 value.
inline constexpr double kEarthMuKm3PerS2 = 398600.4418;
/// Earth's rotation rate relative to inertial space (rad/s), IERS value.
inline constexpr double kEarthRotationRadPerS = 7.292115e-5;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

inline constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
inline constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

}  // namespace aeos
