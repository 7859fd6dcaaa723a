// A scenario: every parameter of the paper's Table I (and the few the paper leaves open), with
// the paper's case-1 values as documented defaults. A scenario plus N and a seed gives an instance.
#pragma once
#include <optional>
#include <string>

#include "core/geometry/orbit.hpp"
#include "core/geometry/visibility.hpp"
#include "core/weather/clouds.hpp"
#include "core/weather/turbulence.hpp"

namespace aeos {

struct TargetParams {
  double side_km = 5.0;                  ///< l_target (Table I)
  double observation_duration_s = 0.15;  ///< d_i (Table I)
  int candidates_per_window = 3;         ///< K: the paper's start, middle and end (Sec. VI)
  /// Shortest window the placement allows; with the 45 deg cone this is Table I's 18 s.
  double window_min_s = 18.0;
  bool operator==(const TargetParams&) const = default;
};

struct ImagingParams {
  double gsd_nadir_m = 0.5;  ///< GSD_nadir (Table I), m/pixel
  double delta_max = 0.25;   ///< delta_max (Table I), largest allowed hidden fraction, eq. (3)
  bool operator==(const ImagingParams&) const = default;
};

struct Scenario {
  std::string name = "default";
  /// 600 km, 98.6 deg (Table I). RAAN and the initial argument of latitude put the middle of the
  /// default observation period on the equator, over the Gulf of Guinea (docs/model.md).
  CircularOrbit orbit{600.0, 98.6, 15.0, -50.46};
  /// Window centres are spread over [0, observation_period_s] (Table I: 1623.79 or 977.95 s).
  double observation_period_s = 1623.79;
  TargetParams targets;
  AttitudeLimits agility;  ///< theta/phi/psi max 45/45/90 deg (Table I), 45 deg off-nadir cone
  ImagingParams imaging;
  CloudParams clouds;
  TurbulenceParams turbulence;
  bool operator==(const Scenario&) const = default;
};

/// The first problem in a scenario, as "key 'group.field': value is ... (expected ...)", or nothing.
std::optional<std::string> find_error_in_scenario(const Scenario& s);

}  // namespace aeos
