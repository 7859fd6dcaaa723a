// The paper's scheduling graph (Sec. III): nodes are the instance's candidate (target, time) pairs,
// and a directed edge i,n -> j,m exists when t_i,n + d + Delta t_i,n-j,m <= t_j,m (eq. 4c), for
// different targets. A virtual start node (attitude 0 at t = 0) has an edge to every node it can
// reach in time. Edges are stored as one bitset row per node, so the environment's state update is
// a few word operations.
#pragma once
#include <cstdint>
#include <vector>

#include "core/scenario/instance.hpp"

namespace aeos {

/// Eq. (4c) between two observations of different targets; d is the observation duration.
bool can_follow(const Node& from, const Node& to, double observation_duration_s);
/// Eq. (4c) from the virtual start node.
bool reachable_from_start(const Node& to);

class Bitset {
 public:
  explicit Bitset(int bits = 0) : words_(static_cast<size_t>((bits + 63) / 64), 0) {}
  void set(int i) { words_[static_cast<size_t>(i) >> 6] |= uint64_t{1} << (i & 63); }
  void reset(int i) { words_[static_cast<size_t>(i) >> 6] &= ~(uint64_t{1} << (i & 63)); }
  bool test(int i) const { return (words_[static_cast<size_t>(i) >> 6] >> (i & 63)) & 1u; }
  std::vector<uint64_t>& words() { return words_; }
  const std::vector<uint64_t>& words() const { return words_; }
  int count() const;
  bool any() const;
  /// Calls fn(i) for each set bit, in increasing order.
  template <class Fn>
  void for_each(Fn&& fn) const {
    for (size_t w = 0; w < words_.size(); ++w)
      for (uint64_t x = words_[w]; x; x &= x - 1) fn(static_cast<int>(w * 64 + static_cast<size_t>(__builtin_ctzll(x))));
  }
  bool operator==(const Bitset&) const = default;

 private:
  std::vector<uint64_t> words_;
};

class SchedulingGraph {
 public:
  explicit SchedulingGraph(const Instance& instance);

  const Instance& instance() const { return *instance_; }
  int size() const { return static_cast<int>(instance_->nodes.size()); }
  /// Successors of node v (indices into Instance::nodes).
  const Bitset& successors(int v) const { return succ_[static_cast<size_t>(v)]; }
  /// Nodes the virtual start can reach.
  const Bitset& start_successors() const { return start_; }
  /// [first, last) node indices of a target (nodes are grouped by target).
  std::pair<int, int> target_nodes(int target) const { return target_range_[static_cast<size_t>(target)]; }
  /// Node indices sorted by capture time (ties by index): a topological order of the DAG.
  const std::vector<int>& time_order() const { return time_order_; }
  long long edge_count() const { return edges_; }

 private:
  const Instance* instance_;
  std::vector<Bitset> succ_;
  Bitset start_;
  std::vector<std::pair<int, int>> target_range_;
  std::vector<int> time_order_;
  long long edges_ = 0;
};

}  // namespace aeos
