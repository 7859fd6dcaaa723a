#include "core/geometry/visibility.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/constants.hpp"

namespace aeos {

LookGeometry look_geometry(const CircularOrbit& orbit, const Vec3& target_ecef_km, const Vec3& north_ecef,
                           double t_s) {
  const Mat3 eci_from_ecef = dcm_ecef_from_eci(t_s).transpose();
  return look_at(state_eci(orbit, t_s), eci_from_ecef * target_ecef_km, eci_from_ecef * north_ecef);
}

LookGeometry look_geometry(const CircularOrbit& orbit, const LatLon& target, double t_s) {
  return look_geometry(orbit, ecef_from_latlon_km(target, kEarthRadiusKm), enu_axes_ecef(target).north, t_s);
}

double visibility_margin_deg(const LookGeometry& g, const AttitudeLimits& limits) {
  return std::min({limits.off_nadir_max_deg - g.off_nadir_deg, limits.roll_max_deg - std::abs(g.attitude.roll_deg),
                   limits.pitch_max_deg - std::abs(g.attitude.pitch_deg),
                   limits.yaw_max_deg - std::abs(g.attitude.yaw_deg), g.elevation_deg});
}

double closest_approach_s(const CircularOrbit& orbit, const LatLon& target, double t_lo_s, double t_hi_s) {
  const Vec3 u_target = ecef_from_latlon_km(target, 1.0);
  auto cos_central = [&](double t) { return state_ecef(orbit, t).r_km.normalized().dot(u_target); };
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = t_lo_s, b = t_hi_s;
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = cos_central(c), fd = cos_central(d);
  while (b - a > 1e-6) {
    if (fc > fd) {
      b = d, d = c, fd = fc;
      c = b - inv_phi * (b - a), fc = cos_central(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + inv_phi * (b - a), fd = cos_central(d);
    }
  }
  return 0.5 * (a + b);
}

namespace {

// Bisection between a time inside the window and one outside, to 1e-6 s.
template <class Margin>
double window_edge_s(const Margin& margin, double inside_s, double outside_s) {
  while (std::abs(outside_s - inside_s) > 1e-6) {
    const double mid = 0.5 * (inside_s + outside_s);
    (margin(mid) > 0.0 ? inside_s : outside_s) = mid;
  }
  return 0.5 * (inside_s + outside_s);
}

}  // namespace

std::optional<Window> pass_window(const CircularOrbit& orbit, const LatLon& target, const AttitudeLimits& limits,
                                  double t_guess_s, double search_half_s) {
  const Vec3 r_target = ecef_from_latlon_km(target, kEarthRadiusKm);
  const Vec3 north = enu_axes_ecef(target).north;
  auto margin = [&](double t) { return visibility_margin_deg(look_geometry(orbit, r_target, north, t), limits); };

  const double t_star = closest_approach_s(orbit, target, t_guess_s - search_half_s, t_guess_s + search_half_s);
  if (margin(t_star) <= 0.0) return std::nullopt;

  // Bracket each edge by stepping outwards; a pass inside a 90 deg cone lasts < 10 min at any LEO
  // altitude, so 60 steps of 20 s always leave the window.
  constexpr double kStepS = 20.0;
  constexpr int kMaxSteps = 60;
  auto bracket = [&](double dir) -> std::optional<double> {
    double inside = t_star;
    for (int k = 1; k <= kMaxSteps; ++k) {
      const double t = t_star + dir * k * kStepS;
      if (margin(t) <= 0.0) return window_edge_s(margin, inside, t);
      inside = t;
    }
    return std::nullopt;
  };
  const auto start = bracket(-1.0), end = bracket(+1.0);
  if (!start || !end) return std::nullopt;
  return Window{*start, *end};
}

std::vector<double> candidate_times_s(const Window& w, double observation_duration_s, int k) {
  std::vector<double> times;
  const double last_start = w.end_s - observation_duration_s;
  if (k < 1 || last_start < w.start_s) return times;
  if (k == 1) return {0.5 * (w.start_s + last_start)};
  times.reserve(static_cast<size_t>(k));
  for (int i = 0; i < k - 1; ++i) times.push_back(w.start_s + (last_start - w.start_s) * i / (k - 1));
  times.push_back(last_start);  // exactly ew - d, not a rounding away from it
  return times;
}

}  // namespace aeos
