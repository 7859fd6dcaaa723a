// aeos generate: draws an instance from a scenario, N and a seed, and writes it as JSON.
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/validators.hpp"
#include "core/io/files.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/instance_stats.hpp"
#include "core/scenario/scenario_json.hpp"

namespace aeos::cli {

Runner add_generate(CLI::App& app) {
  struct Options {
    std::string scenario, output;
    int n = 40;
    uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("generate", "Draw an instance (targets, windows, weather, candidate nodes)");
  sub->add_option("--scenario", opt->scenario, "Scenario JSON file (default: the embedded default scenario)");
  sub->add_option("--n", opt->n, "Number of targets N")->default_val(40)->check(CLI::Range(1, kMaxTargets));
  sub->add_option("--seed", opt->seed, "Seed of the instance (targets and weather)")->default_val(1)->check(seed_validator());
  sub->add_option("-o,--output", opt->output, "Instance JSON to write")->required();
  return [opt] {
    const Scenario s = opt->scenario.empty() ? default_scenario() : load_scenario_file(opt->scenario);
    const Instance inst = generate_instance(s, opt->n, opt->seed);
    write_file_atomic(opt->output, instance_to_text(inst));
    const InstanceStats st = compute_stats(inst);
    std::cout << "wrote " << opt->output << ": scenario '" << s.name << "', N = " << st.n_targets
              << ", seed = " << inst.seed << ", " << st.n_nodes << " candidate nodes\n";
    return 0;
  };
}

}  // namespace aeos::cli
