#include "core/schedule/environment.hpp"

#include <cassert>

#include "core/geometry/transition.hpp"

namespace aeos {

std::array<float, 3> node_features(const Instance& instance, int node) {
  const Node& n = instance.nodes[static_cast<size_t>(node)];
  return {static_cast<float>(instance.scenario.imaging.gsd_nadir_m / n.gsd_m), static_cast<float>(n.f),
          static_cast<float>(n.t_s / instance.scenario.observation_period_s)};
}

Environment::Environment(const SchedulingGraph& graph, EnvConfig config)
    : graph_(&graph), config_(config), removed_(graph.size()), available_(graph.size()) {
  reset();
}

void Environment::reset() {
  removed_ = Bitset(graph_->size());
  available_ = graph_->start_successors();
  last_ = -1;
  schedule_ = Schedule{};
  total_reward_ = 0.0;
}

std::vector<int> Environment::available() const {
  std::vector<int> out;
  out.reserve(static_cast<size_t>(available_.count()));
  available_.for_each([&](int v) { out.push_back(v); });
  return out;
}

Environment::Step Environment::step(int node) {
  assert(is_available(node));
  const Instance& inst = graph_->instance();
  const Node& n = inst.nodes[static_cast<size_t>(node)];
  const Attitude from = last_ < 0 ? kStartAttitude : inst.nodes[static_cast<size_t>(last_)].attitude;
  schedule_.observations.push_back({n, node, transition_time_s(from, n.attitude)});

  const auto [first, end] = graph_->target_nodes(n.target);
  for (int v = first; v < end; ++v) removed_.set(v);
  auto& avail = available_.words();
  const auto& succ = graph_->successors(node).words();
  const auto& gone = removed_.words();
  for (size_t w = 0; w < avail.size(); ++w) avail[w] = succ[w] & ~gone[w];
  last_ = node;

  const double reward = n.profit > 0.0 ? n.profit : config_.penalty;
  total_reward_ += reward;
  return {reward, done()};
}

}  // namespace aeos
