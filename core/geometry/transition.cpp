#include "core/geometry/transition.hpp"

#include <cmath>

namespace aeos {

double transition_angle_deg(const Attitude& from, const Attitude& to) {
  return std::abs(from.roll_deg - to.roll_deg) + std::abs(from.pitch_deg - to.pitch_deg) +
         std::abs(from.yaw_deg - to.yaw_deg);
}

double transition_time_s(double alpha_deg) {
  if (alpha_deg <= 10.0) return 11.66;
  if (alpha_deg <= 30.0) return 5.0 + alpha_deg / 1.5;
  if (alpha_deg <= 60.0) return 10.0 + alpha_deg / 2.0;
  if (alpha_deg <= 90.0) return 16.0 + alpha_deg / 2.5;
  return 22.0 + alpha_deg / 3.0;
}

double transition_time_s(const Attitude& from, const Attitude& to) {
  return transition_time_s(transition_angle_deg(from, to));
}

}  // namespace aeos
