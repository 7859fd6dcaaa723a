// Visible time windows (VTW) of ground targets and the candidate observation times inside them.
// A window is the maximal interval around a pass in which every attitude limit holds and the
// target is above the horizon. Its edges are found by bracketing and bisection to 1 microsecond.
#pragma once
#include <optional>
#include <vector>

#include "core/geometry/attitude.hpp"
#include "core/geometry/orbit.hpp"

namespace aeos {

/// Agility limits (Table I), all in degrees, all > 0.
struct AttitudeLimits {
  double roll_max_deg = 45.0;       ///< theta_max
  double pitch_max_deg = 45.0;      ///< phi_max
  double yaw_max_deg = 90.0;        ///< psi_max
  /// Field-of-regard cone. 45 deg reads theta_max/phi_max as one cone and reproduces Table I's
  /// 18-185 s windows; 90 leaves only the separate roll and pitch limits (docs/model.md).
  double off_nadir_max_deg = 45.0;
  bool operator==(const AttitudeLimits&) const = default;
};

struct Window {
  double start_s = 0.0;  ///< sw_i
  double end_s = 0.0;    ///< ew_i
  double duration_s() const { return end_s - start_s; }
  bool operator==(const Window&) const = default;
};

/// Look geometry from the satellite at t_s to a point on the ground (ECEF position, km).
LookGeometry look_geometry(const CircularOrbit& orbit, const Vec3& target_ecef_km, const Vec3& north_ecef,
                           double t_s);
LookGeometry look_geometry(const CircularOrbit& orbit, const LatLon& target, double t_s);

/// Smallest slack (deg) among all limits and the horizon: > 0 inside the window, < 0 outside.
double visibility_margin_deg(const LookGeometry& g, const AttitudeLimits& limits);

/// Time of closest approach (largest cos of the Earth-central angle between satellite and target)
/// within [t_lo_s, t_hi_s], by golden-section search. The interval must hold one pass only
/// (shorter than half an orbit).
double closest_approach_s(const CircularOrbit& orbit, const LatLon& target, double t_lo_s, double t_hi_s);

/// The window of the pass whose closest approach lies within search_half_s of t_guess_s, or none
/// if the limits are never met on that pass. Edges are accurate to 1e-6 s.
std::optional<Window> pass_window(const CircularOrbit& orbit, const LatLon& target, const AttitudeLimits& limits,
                                  double t_guess_s, double search_half_s = 600.0);

/// K candidate start times spread evenly over [sw, ew - d] (eq. 4b): K = 1 gives the middle, K = 3
/// the paper's start, middle and end. Empty if the window is shorter than d. K >= 1.
std::vector<double> candidate_times_s(const Window& w, double observation_duration_s, int k);

}  // namespace aeos
