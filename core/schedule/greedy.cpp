// The weather-aware greedy reference scheduler.
#include <chrono>

#include "core/schedule/environment.hpp"
#include "core/schedule/schedulers.hpp"

namespace aeos {

void greedy_complete(Environment& env) {
  const Instance& inst = env.graph().instance();
  const double d = inst.scenario.targets.observation_duration_s;
  while (!env.done()) {
    const double free_s = env.last() < 0 ? kStartTimeS : inst.nodes[static_cast<size_t>(env.last())].t_s + d;
    int pick = -1;
    double best = 0.0;
    env.available_mask().for_each([&](int v) {
      const Node& n = inst.nodes[static_cast<size_t>(v)];
      if (n.profit <= 0.0) return;
      const double rate = n.profit / (n.t_s + d - free_s);
      if (pick < 0 || rate > best) pick = v, best = rate;  // ties: lowest index
    });
    if (pick < 0) break;
    env.step(pick);
  }
}

Schedule schedule_greedy(const SchedulingGraph& graph) {
  const auto t0 = std::chrono::steady_clock::now();
  Environment env(graph);
  greedy_complete(env);
  Schedule s = env.schedule();
  s.algorithm = "greedy";
  s.report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace aeos
