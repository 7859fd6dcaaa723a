#include "core/scenario/instance.hpp"

#include <algorithm>
#include <numeric>

#include "core/geometry/constants.hpp"
#include "core/geometry/gsd.hpp"
#include "core/geometry/target.hpp"
#include "core/io/errors.hpp"
#include "core/scenario/placement.hpp"
#include "core/scenario/profit.hpp"
#include "core/util/rng.hpp"

namespace aeos {

Weather make_weather(const Scenario& scenario, uint64_t cloud_seed, uint64_t turbulence_seed) {
  return {strip_frame_for(scenario.orbit, 0.5 * scenario.observation_period_s),
          make_cloud_field(scenario.clouds, cloud_seed), TurbulenceField{scenario.turbulence, turbulence_seed}};
}

Node evaluate_node(const Scenario& scenario, const Weather& weather, const Target& target, int n, double t_s) {
  const Vec3 r_target = ecef_from_latlon_km(target.center, kEarthRadiusKm);
  const Vec3 north = enu_axes_ecef(target.center).north;
  const Vec3 r_sat = state_ecef(scenario.orbit, t_s).r_km;
  const LookGeometry g = look_geometry(scenario.orbit, r_target, north, t_s);

  Node node;
  node.target = target.id;
  node.n = n;
  node.t_s = t_s;
  node.attitude = g.attitude;
  node.off_nadir_deg = g.off_nadir_deg;
  node.gsd_m = gsd_m(scenario.imaging.gsd_nadir_m, scenario.orbit.altitude_km, g.off_nadir_deg);
  node.cloud_fraction = cloud_fraction_seen(weather.clouds, weather.frame, r_sat,
                                            target_corners_ecef_km(target.center, scenario.targets.side_km));
  node.cn2 = cn2_along_line_of_sight(weather.turbulence, weather.frame, r_sat, r_target);
  node.f = suitability(node.cn2, node.cloud_fraction, scenario.turbulence.cn2_max, scenario.imaging.delta_max);
  node.profit = observation_profit(scenario.imaging.gsd_nadir_m, node.gsd_m, node.f);
  return node;
}

Instance generate_instance(const Scenario& scenario, int n, uint64_t seed) {
  if (auto err = find_error_in_scenario(scenario)) throw InputError("scenario '" + scenario.name + "': " + *err);
  if (n < 1 || n > kMaxTargets)
    throw InputError("N = " + std::to_string(n) + " is outside [1, " + std::to_string(kMaxTargets) + "]");

  const PlacementCalibration cal = calibrate_placement(scenario);
  const double period = scenario.observation_period_s;
  if (period < cal.max_window_s) {
    throw InputError("scenario '" + scenario.name + "': key 'observation_period_s': " + std::to_string(period) +
                     " s is shorter than the longest window (" + std::to_string(cal.max_window_s) + " s)");
  }

  Rng rng(seed);
  Instance inst;
  inst.scenario = scenario;
  inst.seed = seed;
  const uint64_t cloud_seed = rng.next_u64();
  const uint64_t turbulence_seed = rng.next_u64();
  inst.weather = make_weather(scenario, cloud_seed, turbulence_seed);

  // Window centres uniform over the period, kept clear of its ends so every window fits inside;
  // offsets uniform across the track. Draws whose window falls outside the period or below
  // window_min_s (the calibration holds at mid-period; latitude shifts it slightly) are redrawn.
  const double half = 0.5 * cal.max_window_s;
  std::vector<Target> drawn;
  drawn.reserve(static_cast<size_t>(n));
  constexpr int kMaxTries = 1000;
  for (int k = 0; k < n; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < kMaxTries && !placed; ++attempt) {
      const double t_c = rng.uniform(half, period - half);
      const double cross = rng.uniform(-cal.max_cross_track_km, cal.max_cross_track_km);
      const LatLon p = offset_from_track(scenario.orbit, t_c, cross);
      const auto w = pass_window(scenario.orbit, p, scenario.agility, t_c, 300.0);
      if (!w || w->duration_s() < scenario.targets.window_min_s || w->start_s < 0.0 || w->end_s > period) continue;
      drawn.push_back({k, p, *w});
      placed = true;
    }
    if (!placed) throw InputError("scenario '" + scenario.name + "': could not place a target with a window of at " +
                                  "least targets.window_min_s inside the observation period");
  }

  // Ids follow window start; ties keep the draw order.
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const Target& a, const Target& b) { return a.window.start_s < b.window.start_s; });
  inst.targets.reserve(drawn.size());
  for (size_t i = 0; i < drawn.size(); ++i) inst.targets.push_back({static_cast<int>(i), drawn[i].center, drawn[i].window});

  const int k_cand = scenario.targets.candidates_per_window;
  inst.nodes.reserve(inst.targets.size() * static_cast<size_t>(k_cand));
  for (const Target& t : inst.targets) {
    const auto times = candidate_times_s(t.window, scenario.targets.observation_duration_s, k_cand);
    for (size_t m = 0; m < times.size(); ++m)
      inst.nodes.push_back(evaluate_node(scenario, inst.weather, t, static_cast<int>(m), times[m]));
  }
  return inst;
}

}  // namespace aeos
