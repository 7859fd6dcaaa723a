// Summary figures of an instance, as `aeos inspect` prints them.
#pragma once
#include "core/scenario/instance.hpp"

namespace aeos {

struct InstanceStats {
  int n_targets = 0;
  int n_nodes = 0;
  double window_min_s = 0.0, window_mean_s = 0.0, window_max_s = 0.0;
  double first_window_start_s = 0.0, last_window_end_s = 0.0;  ///< the span the windows cover
  double share_f1 = 0.0;               ///< nodes with f = 1
  double share_cloud_blocked = 0.0;    ///< nodes with delta >= delta_max
  double share_turbulence_blocked = 0.0;  ///< nodes with C_n^2 > C_n,max^2
  double mean_profit = 0.0;            ///< over all nodes
  double mean_cloud_fraction = 0.0;
  double off_nadir_max_deg = 0.0;
  double gsd_max_m = 0.0;
  int targets_with_useful_node = 0;    ///< targets with at least one node of profit > 0
};

InstanceStats compute_stats(const Instance& inst);

}  // namespace aeos
