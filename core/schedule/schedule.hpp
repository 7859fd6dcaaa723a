// A schedule: the ordered observations a scheduler chose, each with its capture time, attitude,
// the slew that led to it, and its profit, plus what the solver reports about itself.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/instance.hpp"

namespace aeos {

/// The satellite's state before the first observation: nadir pointing at t = 0 (paper Sec. VI:
/// theta_0 = phi_0 = psi_0 = 0), the "virtual start node" of the graph.
inline constexpr Attitude kStartAttitude{0.0, 0.0, 0.0};
inline constexpr double kStartTimeS = 0.0;

struct Observation {
  Node node;                  ///< target, capture time, attitude, weather and profit at that time
  int node_index = -1;        ///< index into Instance::nodes, or -1 for a time off the candidate grid
  double transition_s = 0.0;  ///< slew from the previous observation (or the start), eqs. (1)-(2)
  bool operator==(const Observation&) const = default;
};

/// What a solver says about its result (meaningful for `exact`; others leave the defaults).
struct SolverReport {
  double wall_s = 0.0;            ///< time spent solving
  bool proven_optimal = false;    ///< the schedule's profit is the optimum over the candidate nodes
  std::optional<double> upper_bound;  ///< no schedule over the candidate nodes earns more
  long long labels = 0;           ///< work done (labels created), for `exact`
  std::string stopped;            ///< why and where `exact` stopped short of a proof ("" if it finished)
  bool operator==(const SolverReport&) const = default;
};

struct Schedule {
  std::string algorithm;
  std::vector<Observation> observations;  ///< in time order
  SolverReport report;
  double total_profit() const {
    double p = 0.0;
    for (const Observation& o : observations) p += o.node.profit;
    return p;
  }
  bool operator==(const Schedule&) const = default;
};

}  // namespace aeos
