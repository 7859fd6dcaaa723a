// Pointing the satellite at a ground point: the orbital frame, the roll/pitch/yaw convention, and
// the attitude (and off-nadir angle) that images a target at a given time.
//
// Convention (docs/model.md, "Attitude"): the orbital frame O has x along the inertial velocity,
// z towards nadir and y = z x x (the negative orbit normal). The body frame is O rotated by roll
// theta about x, then pitch phi about the new y, then yaw psi about the new z (intrinsic x-y'-z''):
// R_OB = Rx(theta) Ry(phi) Rz(psi). The camera looks along body +z, its image rows along body +x.
#pragma once
#include "core/geometry/frames.hpp"
#include "core/geometry/orbit.hpp"

namespace aeos {

struct Attitude {
  double roll_deg = 0.0;   ///< theta, about the along-track axis
  double pitch_deg = 0.0;  ///< phi, about the cross-track axis
  double yaw_deg = 0.0;    ///< psi, about the boresight
  bool operator==(const Attitude&) const = default;
};

/// Axes of the orbital frame expressed in ECI. Needs a non-degenerate state (r, v not parallel).
struct OrbitalFrame {
  Vec3 x, y, z;
};
OrbitalFrame orbital_frame(const OrbitState& sat_eci);

/// Unit boresight in the orbital frame after roll then pitch: (sin phi, -sin theta cos phi, cos theta cos phi).
Vec3 boresight_orbital(double roll_deg, double pitch_deg);

/// Off-nadir angle (deg) of the boresight for a roll and a pitch: acos(cos theta cos phi).
double off_nadir_deg_from_roll_pitch(double roll_deg, double pitch_deg);

/// Everything about one line of sight from the satellite to a ground point.
struct LookGeometry {
  Attitude attitude;             ///< yaw chosen to align image rows with the target's north edge
  double off_nadir_deg = 0.0;    ///< angle between boresight and nadir
  double elevation_deg = 0.0;    ///< satellite's elevation above the target's horizon
  double slant_range_km = 0.0;   ///< satellite-to-target distance
};

/// Attitude that points the boresight from the satellite (ECI state) at target_eci (km) and turns
/// the image frame so its rows run along target_north_eci (unit, tangent at the target).
/// The yaw is reduced modulo 90 deg into (-45, 45]: the target is a square, so any of the four
/// alignments images it identically and the smallest rotation is the one an operator would command.
LookGeometry look_at(const OrbitState& sat_eci, const Vec3& target_eci_km, const Vec3& target_north_eci);

}  // namespace aeos
