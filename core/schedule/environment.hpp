// The scheduling MDP of Sec. V: the state is the graph of still-feasible nodes plus the last action,
// an action schedules one node, and the episode ends when no action is left. One environment
// serves training, evaluation, the CLI and the studio.
//
// step() is incremental: the available set is successors(last) minus the nodes of every scheduled
// target, a few word operations on bitsets; nothing is rebuilt. Edges are transitive here (eq. (1)
// is subadditive and eq. (2) a metric, so a node reachable through another is reachable directly),
// which is why successors(last) is exactly "every node still reachable from the last action".
#pragma once
#include <array>
#include <vector>

#include "core/schedule/graph.hpp"
#include "core/schedule/schedule.hpp"

namespace aeos {

struct EnvConfig {
  /// Reward of an action whose profit is 0 (clouds or turbulence): the paper's "penalty", whose
  /// value it does not give. -0.1 is a tenth of a perfect nadir image (docs/model.md).
  double penalty = -0.1;
};

/// Normalised node features (GSD, f, t) of the paper (Sec. III): GSD_nadir / GSD in (0, 1], f in
/// {0, 1}, and t / observation period in [0, 1].
std::array<float, 3> node_features(const Instance& instance, int node);

class Environment {
 public:
  Environment(const SchedulingGraph& graph, EnvConfig config = {});

  /// Back to the virtual start node with every reachable node available.
  void reset();

  struct Step {
    double reward = 0.0;
    bool done = false;
  };
  /// Schedules `node`. Precondition: is_available(node).
  Step step(int node);

  bool done() const { return !available_.any(); }
  bool is_available(int node) const { return available_.test(node); }
  const Bitset& available_mask() const { return available_; }
  /// Available nodes in index order.
  std::vector<int> available() const;
  /// The last action, or -1 at the virtual start.
  int last() const { return last_; }
  const Schedule& schedule() const { return schedule_; }
  double total_reward() const { return total_reward_; }
  const SchedulingGraph& graph() const { return *graph_; }
  const EnvConfig& config() const { return config_; }

 private:
  const SchedulingGraph* graph_;
  EnvConfig config_;
  Bitset removed_;    // nodes of targets already scheduled
  Bitset available_;
  int last_ = -1;
  Schedule schedule_;
  double total_reward_ = 0.0;
};

}  // namespace aeos
