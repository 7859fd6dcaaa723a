#include "core/schedule/graph.hpp"

#include <algorithm>
#include <numeric>

#include "core/geometry/transition.hpp"
#include "core/schedule/schedule.hpp"

namespace aeos {

bool can_follow(const Node& from, const Node& to, double observation_duration_s) {
  return from.target != to.target &&
         from.t_s + observation_duration_s + transition_time_s(from.attitude, to.attitude) <= to.t_s;
}

bool reachable_from_start(const Node& to) {
  return kStartTimeS + transition_time_s(kStartAttitude, to.attitude) <= to.t_s;
}

int Bitset::count() const {
  int c = 0;
  for (uint64_t w : words_) c += __builtin_popcountll(w);
  return c;
}

bool Bitset::any() const {
  return std::any_of(words_.begin(), words_.end(), [](uint64_t w) { return w != 0; });
}

SchedulingGraph::SchedulingGraph(const Instance& instance) : instance_(&instance), start_(size()) {
  const int n = size();
  const auto& nodes = instance.nodes;
  const double d = instance.scenario.targets.observation_duration_s;
  time_order_.resize(static_cast<size_t>(n));
  std::iota(time_order_.begin(), time_order_.end(), 0);
  std::stable_sort(time_order_.begin(), time_order_.end(),
                   [&](int a, int b) { return nodes[static_cast<size_t>(a)].t_s < nodes[static_cast<size_t>(b)].t_s; });

  target_range_.assign(instance.targets.size(), {0, 0});
  for (int v = n - 1; v >= 0; --v) target_range_[static_cast<size_t>(nodes[static_cast<size_t>(v)].target)].first = v;
  for (int v = 0; v < n; ++v) target_range_[static_cast<size_t>(nodes[static_cast<size_t>(v)].target)].second = v + 1;

  succ_.assign(static_cast<size_t>(n), Bitset(n));
  // Only later nodes can follow (Delta t > 0): walk the time order from each node onwards.
  for (int p = 0; p < n; ++p) {
    const int v = time_order_[static_cast<size_t>(p)];
    const Node& a = nodes[static_cast<size_t>(v)];
    if (reachable_from_start(a)) start_.set(v);
    for (int q = p + 1; q < n; ++q) {
      const int w = time_order_[static_cast<size_t>(q)];
      if (can_follow(a, nodes[static_cast<size_t>(w)], d)) succ_[static_cast<size_t>(v)].set(w), ++edges_;
    }
  }
}

}  // namespace aeos
