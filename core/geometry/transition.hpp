// Attitude transition time between two observations: the piecewise-linear law of Liu et al. (2017)
// that the paper uses, eq. (1), applied to the summed angular displacement of eq. (2).
#pragma once
#include "core/geometry/attitude.hpp"

namespace aeos {

/// Eq. (2): alpha = |d roll| + |d pitch| + |d yaw| (deg).
double transition_angle_deg(const Attitude& from, const Attitude& to);

/// Eq. (1): time (s) to slew through alpha_deg (>= 0). Taken literally from the paper, including its
/// constant 11.66 s below 10 deg (the next branch starts at 11.667 s, a 7 ms step).
double transition_time_s(double alpha_deg);

/// Eq. (1) of eq. (2).
double transition_time_s(const Attitude& from, const Attitude& to);

}  // namespace aeos
