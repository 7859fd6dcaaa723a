#include "core/scenario/instance_stats.hpp"

#include <algorithm>
#include <limits>

namespace aeos {

InstanceStats compute_stats(const Instance& inst) {
  InstanceStats st;
  st.n_targets = inst.n_targets();
  st.n_nodes = static_cast<int>(inst.nodes.size());
  if (!inst.targets.empty()) {
    st.window_min_s = std::numeric_limits<double>::infinity();
    st.first_window_start_s = std::numeric_limits<double>::infinity();
    st.last_window_end_s = -std::numeric_limits<double>::infinity();
    double sum = 0.0;
    for (const Target& t : inst.targets) {
      const double d = t.window.duration_s();
      st.window_min_s = std::min(st.window_min_s, d);
      st.window_max_s = std::max(st.window_max_s, d);
      sum += d;
      st.first_window_start_s = std::min(st.first_window_start_s, t.window.start_s);
      st.last_window_end_s = std::max(st.last_window_end_s, t.window.end_s);
    }
    st.window_mean_s = sum / st.n_targets;
  }
  if (!inst.nodes.empty()) {
    std::vector<char> useful(inst.targets.size(), 0);
    int f1 = 0, clouds = 0, turb = 0;
    double profit = 0.0, delta = 0.0;
    for (const Node& n : inst.nodes) {
      f1 += n.f;
      clouds += n.cloud_fraction >= inst.scenario.imaging.delta_max;
      turb += n.cn2 > inst.scenario.turbulence.cn2_max;
      profit += n.profit;
      delta += n.cloud_fraction;
      st.off_nadir_max_deg = std::max(st.off_nadir_max_deg, n.off_nadir_deg);
      st.gsd_max_m = std::max(st.gsd_max_m, n.gsd_m);
      if (n.profit > 0.0) useful[static_cast<size_t>(n.target)] = 1;
    }
    const double nn = static_cast<double>(st.n_nodes);
    st.share_f1 = f1 / nn;
    st.share_cloud_blocked = clouds / nn;
    st.share_turbulence_blocked = turb / nn;
    st.mean_profit = profit / nn;
    st.mean_cloud_fraction = delta / nn;
    st.targets_with_useful_node = static_cast<int>(std::count(useful.begin(), useful.end(), 1));
  }
  return st;
}

}  // namespace aeos
