// Target placement: where to put targets so that their windows spread over the observation period
// and last between window_min_s and the longest pass (docs/model.md, "Placement").
#pragma once
#include "core/scenario/scenario.hpp"

namespace aeos {

struct PlacementCalibration {
  double max_cross_track_km = 0.0;  ///< |offset| from the ground track whose window is window_min_s
  double max_window_s = 0.0;        ///< window of a target right under the track
};

/// Calibrates the cross-track offset range at mid-observation by bisection on the window length.
/// Throws InputError when even a target under the track has a window shorter than window_min_s.
PlacementCalibration calibrate_placement(const Scenario& s);

/// Point on the ground offset by cross_km (great-circle distance, positive to the left of the
/// direction of motion) from the sub-satellite point at t_s, perpendicular to the ground track.
LatLon offset_from_track(const CircularOrbit& orbit, double t_s, double cross_km);

}  // namespace aeos
