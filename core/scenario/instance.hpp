// An instance: a scenario, N targets and a seed, fully drawn: targets with their visible windows,
// the weather layers, and every candidate node (target, capture time) with its geometry, weather
// and profit. Same scenario + N + seed gives the same instance, bit for bit.
#pragma once
#include <cstdint>
#include <vector>

#include "core/geometry/attitude.hpp"
#include "core/geometry/visibility.hpp"
#include "core/scenario/scenario.hpp"
#include "core/weather/clouds.hpp"
#include "core/weather/strip_frame.hpp"
#include "core/weather/turbulence.hpp"

namespace aeos {

struct Target {
  int id = 0;        ///< index in Instance::targets; targets are sorted by window start
  LatLon center;     ///< centre of the square on the spherical Earth
  Window window;     ///< [sw_i, ew_i]
  bool operator==(const Target&) const = default;
};

/// A candidate observation: target i captured at t_{i,n} (one node of the paper's graph).
struct Node {
  int target = 0;              ///< index into Instance::targets
  int n = 0;                   ///< candidate number within the window, 0 = earliest
  double t_s = 0.0;            ///< capture start t_{i,n}
  Attitude attitude;           ///< theta, phi, psi at t_{i,n}
  double off_nadir_deg = 0.0;
  double gsd_m = 0.0;          ///< GSD_{i,n}
  double cloud_fraction = 0.0; ///< delta_{i,n}, seen along the line of sight
  double cn2 = 0.0;            ///< C_n^2(i,n), m^-2/3
  int f = 0;                   ///< eq. (3)
  double profit = 0.0;         ///< rho_{i,n}, eq. (5)
  bool operator==(const Node&) const = default;
};

struct Weather {
  StripFrame frame;            ///< grid frame shared by both layers
  CloudField clouds;
  TurbulenceField turbulence;
  bool operator==(const Weather&) const = default;
};

struct Instance {
  Scenario scenario;
  uint64_t seed = 0;
  Weather weather;
  std::vector<Target> targets;
  std::vector<Node> nodes;     ///< grouped by target, in time order within a target
  int n_targets() const { return static_cast<int>(targets.size()); }
  bool operator==(const Instance&) const = default;
};

/// Largest N that generate_instance accepts.
inline constexpr int kMaxTargets = 100000;

/// Draws an instance. Throws InputError if the scenario is invalid, n is outside [1, kMaxTargets],
/// or the scenario cannot hold windows of window_min_s.
Instance generate_instance(const Scenario& scenario, int n, uint64_t seed);

/// Geometry, weather and profit of capturing `target` at t_s (used for every candidate node, and
/// by schedulers that consider other times).
Node evaluate_node(const Scenario& scenario, const Weather& weather, const Target& target, int n, double t_s);

/// Weather layers of a scenario for given layer seeds (the frame follows the orbit).
Weather make_weather(const Scenario& scenario, uint64_t cloud_seed, uint64_t turbulence_seed);

}  // namespace aeos
