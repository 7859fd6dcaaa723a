#include "core/schedule/check.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "core/geometry/transition.hpp"

namespace aeos {

namespace {

bool close(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }

}  // namespace

std::vector<std::string> check_schedule(const Instance& instance, const Schedule& schedule) {
  std::vector<std::string> errors;
  auto fail = [&](size_t k, const std::string& what) {
    std::ostringstream ss;
    ss << "observation " << k << ": " << what;
    errors.push_back(ss.str());
  };
  const double d = instance.scenario.targets.observation_duration_s;
  std::set<int> seen;
  double prev_t = kStartTimeS, prev_d = 0.0;
  Attitude prev_att = kStartAttitude;
  for (size_t k = 0; k < schedule.observations.size(); ++k) {
    const Observation& o = schedule.observations[k];
    const Node& n = o.node;
    if (n.target < 0 || n.target >= instance.n_targets()) {
      fail(k, "target " + std::to_string(n.target) + " does not exist");
      continue;
    }
    const Target& t = instance.targets[static_cast<size_t>(n.target)];
    if (!seen.insert(n.target).second) fail(k, "target " + std::to_string(n.target) + " observed twice (4d)");
    if (n.t_s < t.window.start_s || n.t_s > t.window.end_s - d) fail(k, "capture outside the window (4b)");

    const Node truth = evaluate_node(instance.scenario, instance.weather, t, n.n, n.t_s);
    if (!close(truth.attitude.roll_deg, n.attitude.roll_deg, 1e-9) ||
        !close(truth.attitude.pitch_deg, n.attitude.pitch_deg, 1e-9) ||
        !close(truth.attitude.yaw_deg, n.attitude.yaw_deg, 1e-9))
      fail(k, "attitude differs from the one that points at the target");
    if (!close(truth.gsd_m, n.gsd_m, 1e-9)) fail(k, "GSD differs from the model");
    if (!close(truth.cloud_fraction, n.cloud_fraction, 1e-9) || !close(truth.cn2, n.cn2, 1e-9) || truth.f != n.f)
      fail(k, "weather (cloud fraction, C_n^2 or f) differs from the model");
    if (!close(truth.profit, n.profit, 1e-9)) fail(k, "profit differs from eq. (5)");
    if (o.node_index >= 0) {
      if (o.node_index >= static_cast<int>(instance.nodes.size()) ||
          instance.nodes[static_cast<size_t>(o.node_index)].target != n.target ||
          instance.nodes[static_cast<size_t>(o.node_index)].t_s != n.t_s)
        fail(k, "node_index does not name this target's candidate at this time");
    }

    const double dt = transition_time_s(prev_att, truth.attitude);
    if (!close(o.transition_s, dt, 1e-9)) fail(k, "transition_s differs from eq. (1)");
    if (prev_t + prev_d + dt > n.t_s + 1e-9) fail(k, "too close to the previous observation (4c)");
    prev_t = n.t_s;
    prev_d = d;
    prev_att = truth.attitude;
  }
  return errors;
}

}  // namespace aeos
