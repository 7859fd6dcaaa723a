// aeos inspect: summary figures of an instance file, as text or as JSON.
#include <cstdio>
#include <iostream>

#include "app/cli/commands.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/instance_stats.hpp"

namespace aeos::cli {

namespace {

void print_text(const std::string& path, const Instance& inst, const InstanceStats& st) {
  const Scenario& s = inst.scenario;
  std::printf("instance      %s (%s)\n", path.c_str(), kInstanceFormat);
  std::printf("scenario      %s, N = %d, seed = %llu, K = %d candidate times per window\n", s.name.c_str(),
              st.n_targets, static_cast<unsigned long long>(inst.seed), s.targets.candidates_per_window);
  std::printf("orbit         %.1f km, %.2f deg inclination, period %.1f s\n", s.orbit.altitude_km,
              s.orbit.inclination_deg, orbit_period_s(s.orbit.altitude_km));
  std::printf("period        %.2f s in the scenario; windows cover %.2f .. %.2f s (%.2f s)\n",
              s.observation_period_s, st.first_window_start_s, st.last_window_end_s,
              st.last_window_end_s - st.first_window_start_s);
  std::printf("windows       min %.2f s, mean %.2f s, max %.2f s (Table I: 18-185 s)\n", st.window_min_s,
              st.window_mean_s, st.window_max_s);
  std::printf("nodes         %d; off-nadir up to %.2f deg, GSD up to %.3f m\n", st.n_nodes, st.off_nadir_max_deg,
              st.gsd_max_m);
  std::printf("weather       P_clouds %.2f, P_Cn2 %.2f: mean cloud fraction seen %.3f; %.1f %% of nodes "
              "blocked by clouds, %.1f %% by turbulence\n",
              s.clouds.p_clouds, s.turbulence.p_cn2, st.mean_cloud_fraction, 100.0 * st.share_cloud_blocked,
              100.0 * st.share_turbulence_blocked);
  std::printf("suitability   f = 1 at %.1f %% of nodes; %d of %d targets have a node with profit > 0\n",
              100.0 * st.share_f1, st.targets_with_useful_node, st.n_targets);
  std::printf("profit        mean %.4f per node\n", st.mean_profit);
}

}  // namespace

Runner add_inspect(CLI::App& app) {
  struct Options {
    std::string input;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("inspect", "Print summary figures of an instance file");
  sub->add_option("instance", opt->input, "Instance JSON file")->required();
  sub->add_flag("--json", opt->json, "Print the figures as JSON");
  return [opt] {
    const Instance inst = load_instance_file(opt->input);
    const InstanceStats st = compute_stats(inst);
    if (!opt->json) {
      print_text(opt->input, inst, st);
      return 0;
    }
    Json j = {{"instance", opt->input},
              {"scenario", inst.scenario.name},
              {"n_targets", st.n_targets},
              {"seed", inst.seed},
              {"n_nodes", st.n_nodes},
              {"observation_period_s", inst.scenario.observation_period_s},
              {"windows_cover_s", {st.first_window_start_s, st.last_window_end_s}},
              {"window_min_s", st.window_min_s},
              {"window_mean_s", st.window_mean_s},
              {"window_max_s", st.window_max_s},
              {"share_f1", st.share_f1},
              {"share_cloud_blocked", st.share_cloud_blocked},
              {"share_turbulence_blocked", st.share_turbulence_blocked},
              {"mean_cloud_fraction", st.mean_cloud_fraction},
              {"mean_profit", st.mean_profit},
              {"targets_with_useful_node", st.targets_with_useful_node}};
    std::cout << j.dump(2) << "\n";
    return 0;
  };
}

}  // namespace aeos::cli
