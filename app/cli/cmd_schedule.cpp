// aeos schedule: runs one scheduler on an instance and writes the schedule (JSON, optional CSV);
// aeos check: verifies a schedule file against its instance with the independent check.
#include <cstdio>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/validators.hpp"
#include "core/io/files.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/schedule/check.hpp"
#include "core/schedule/schedule_json.hpp"
#include "core/schedule/schedulers.hpp"

namespace aeos::cli {

Runner add_schedule(CLI::App& app) {
  struct Options {
    std::string input, output, csv, algo, model;
    double time_limit_s = 60.0, slew_power_w = 100.0;
  };
  auto opt = std::make_shared<Options>();
  std::string names;
  for (const auto& n : scheduler_names()) names += (names.empty() ? "" : ", ") + n;
  CLI::App* sub = app.add_subcommand("schedule", "Schedule an instance with one algorithm");
  sub->add_option("instance", opt->input, "Instance JSON file")->required();
  sub->add_option("--algo", opt->algo, "Algorithm: " + names)->required();
  sub->add_option("-o,--output", opt->output, "Schedule JSON to write")->required();
  sub->add_option("--csv", opt->csv, "Also write the observations as CSV");
  sub->add_option("--time-limit", opt->time_limit_s, "exact: seconds before it returns its best with a bound")
      ->default_val(60.0)
      ->check(finite_positive());
  sub->add_option("--model", opt->model, "dqn: model file (default: the shipped N = 40 model)");
  sub->add_option("--slew-power", opt->slew_power_w, "Power drawn while slewing, W (energy metrics)")
      ->default_val(100.0)
      ->check(finite_positive());
  return [opt] {
    const Instance inst = load_instance_file(opt->input);
    const SchedulingGraph graph(inst);
    SchedulerOptions so;
    so.time_limit_s = opt->time_limit_s;
    so.model_path = opt->model;
    const Schedule s = run_scheduler(opt->algo, graph, so);
    // The optimum for "% of optimum": exact itself, or a run of it (milliseconds at these sizes).
    const Schedule best = opt->algo == "exact" ? s : schedule_exact(graph, so);
    std::optional<double> optimum;
    if (best.report.proven_optimal) optimum = best.total_profit();
    const ScheduleMetrics m = compute_metrics(s, MetricsConfig{opt->slew_power_w}, optimum);
    const std::string json = schedule_to_json(inst, s, m).dump(1) + "\n";
    const std::string csv = opt->csv.empty() ? "" : schedule_to_csv(s);
    write_file_atomic(opt->output, json);
    if (!opt->csv.empty()) write_file_atomic(opt->csv, csv);
    std::printf("%s: %d observations, profit %.4f, precision %.1f %%, discarded %d, manoeuvres %.1f s "
                "(%.1f s into discarded images, %.0f J)\n",
                s.algorithm.c_str(), m.n_scheduled, m.profit, 100.0 * m.precision, m.discarded, m.manoeuvre_s,
                m.wasted_manoeuvre_s, m.wasted_energy_j);
    if (m.profit_pct_of_optimum) {
      std::printf("optimum %.4f: this schedule earns %.2f %% of it\n", *m.optimum, *m.profit_pct_of_optimum);
    } else {
      const double ub = best.report.upper_bound.value_or(0.0);
      std::printf("optimum not proven: exact %s; its best %.4f, upper bound %.4f, gap at most %.1f %% "
                  "(a longer --time-limit may prove it)\n",
                  best.report.stopped.c_str(), best.total_profit(), ub,
                  ub > 0.0 ? 100.0 * (ub - best.total_profit()) / ub : 0.0);
    }
    std::printf("wrote %s%s%s (%.3f s)\n", opt->output.c_str(), opt->csv.empty() ? "" : " and ", opt->csv.c_str(),
                s.report.wall_s);
    return 0;
  };
}

Runner add_check(CLI::App& app) {
  struct Options {
    std::string instance, schedule;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("check", "Verify a schedule against its instance (exit 1 if infeasible)");
  sub->add_option("instance", opt->instance, "Instance JSON file")->required();
  sub->add_option("schedule", opt->schedule, "Schedule JSON file")->required();
  return [opt] {
    const Instance inst = load_instance_file(opt->instance);
    const Schedule s = load_schedule_file(opt->schedule, inst);
    const auto errors = check_schedule(inst, s);
    if (errors.empty()) {
      std::printf("%s: feasible, %zu observations, profit %.4f\n", opt->schedule.c_str(), s.observations.size(),
                  s.total_profit());
      return 0;
    }
    for (const auto& e : errors) std::cerr << opt->schedule << ": " << e << "\n";
    return 1;
  };
}

}  // namespace aeos::cli
