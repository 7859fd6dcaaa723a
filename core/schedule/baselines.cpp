// MaxResolution and MaxTargets: the paper's baselines, as docs/model.md ("Baselines") reads them.
#include <algorithm>
#include <chrono>
#include <numeric>

#include "core/geometry/transition.hpp"
#include "core/schedule/schedulers.hpp"

namespace aeos {

namespace {

double elapsed_s(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Fills in transition_s along a time-ordered sequence of observations.
void set_transitions(Schedule& s) {
  Attitude prev = kStartAttitude;
  for (Observation& o : s.observations) {
    o.transition_s = transition_time_s(prev, o.node.attitude);
    prev = o.node.attitude;
  }
}

}  // namespace

Schedule schedule_max_resolution(const SchedulingGraph& graph) {
  const auto t0 = std::chrono::steady_clock::now();
  const Instance& inst = graph.instance();
  const double d = inst.scenario.targets.observation_duration_s;
  // The sharpest candidate of each target: the middle one for odd K, in general the smallest GSD.
  std::vector<int> best(inst.targets.size(), -1);
  for (int v = 0; v < graph.size(); ++v) {
    int& b = best[static_cast<size_t>(inst.nodes[static_cast<size_t>(v)].target)];
    if (b < 0 || inst.nodes[static_cast<size_t>(v)].gsd_m < inst.nodes[static_cast<size_t>(b)].gsd_m) b = v;
  }
  std::vector<int> order;  // a target without candidates (not a loadable instance) is skipped
  for (int v : best)
    if (v >= 0) order.push_back(v);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return inst.nodes[static_cast<size_t>(a)].gsd_m < inst.nodes[static_cast<size_t>(b)].gsd_m;
  });

  std::vector<int> seq;  // node indices in time order
  for (int v : order) {
    const Node& n = inst.nodes[static_cast<size_t>(v)];
    const auto pos = std::upper_bound(seq.begin(), seq.end(), n.t_s, [&](double t, int u) {
      return t < inst.nodes[static_cast<size_t>(u)].t_s;
    });
    const bool after_prev = pos == seq.begin() ? reachable_from_start(n)
                                               : can_follow(inst.nodes[static_cast<size_t>(*(pos - 1))], n, d);
    const bool before_next = pos == seq.end() || can_follow(n, inst.nodes[static_cast<size_t>(*pos)], d);
    if (after_prev && before_next) seq.insert(pos, v);
  }

  Schedule s;
  s.algorithm = "max-resolution";
  for (int v : seq) s.observations.push_back({inst.nodes[static_cast<size_t>(v)], v, 0.0});
  set_transitions(s);
  s.report.wall_s = elapsed_s(t0);
  return s;
}

Schedule schedule_max_targets(const SchedulingGraph& graph) {
  const auto t0 = std::chrono::steady_clock::now();
  const Instance& inst = graph.instance();
  const double d = inst.scenario.targets.observation_duration_s;
  std::vector<int> order(inst.targets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const Window& wa = inst.targets[static_cast<size_t>(a)].window;
    const Window& wb = inst.targets[static_cast<size_t>(b)].window;
    return wa.start_s != wb.start_s ? wa.start_s < wb.start_s : wa.end_s < wb.end_s;
  });

  Schedule s;
  s.algorithm = "max-targets";
  double free_s = kStartTimeS;  // when the previous capture ends
  Attitude prev = kStartAttitude;
  for (int ti : order) {
    const Target& t = inst.targets[static_cast<size_t>(ti)];
    const double lo = std::max(t.window.start_s, free_s), hi = t.window.end_s - d;
    if (lo > hi) continue;
    // slack(t) >= 0 when a capture at t can follow the previous one. Slew time changes far slower
    // than time itself (attitude rates < 1 deg/s, eq. (1) slopes <= 1/1.5 s/deg), so slack grows
    // with t and the earliest feasible time is its root.
    auto slack = [&](double time) {
      const Node n = evaluate_node(inst.scenario, inst.weather, t, -1, time);
      return time - free_s - transition_time_s(prev, n.attitude);
    };
    double when;
    if (slack(lo) >= 0.0) {
      when = lo;
    } else if (slack(hi) < 0.0) {
      continue;
    } else {
      double a = lo, b = hi;  // slack(a) < 0 <= slack(b)
      while (b - a > 1e-6) {
        const double m = 0.5 * (a + b);
        (slack(m) >= 0.0 ? b : a) = m;
      }
      when = b;
    }
    const Node n = evaluate_node(inst.scenario, inst.weather, t, -1, when);
    s.observations.push_back({n, -1, transition_time_s(prev, n.attitude)});
    free_s = when + d;
    prev = n.attitude;
  }
  s.report.wall_s = elapsed_s(t0);
  return s;
}

}  // namespace aeos
