// Benchmarks of the learned scheduler through its plain interface (issue 4): a full greedy
// inference episode on N = 100 (target: median under 50 ms on one core). Training throughput is
// reported by `aeos train` itself (transitions/s).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/learn/dqn.hpp"
#include "core/scenario/scenario_json.hpp"

namespace {

using namespace aeos;

std::shared_ptr<const DqnPolicy> bench_policy() {
  // Inference cost does not depend on the weights: the shipped model if present, else a fresh one.
  static std::shared_ptr<const DqnPolicy> policy = [] {
    const std::string shipped = default_model_path();
    if (std::filesystem::exists(shipped)) return DqnPolicy::load(shipped);
    TrainConfig c;
    c.episodes = 1;
    c.output = (std::filesystem::temp_directory_path() / "aeos_bench_model.pt").string();
    train_dqn(c, nullptr);
    return DqnPolicy::load(c.output);
  }();
  return policy;
}

void BM_DqnEpisode(benchmark::State& state) {
  const auto policy = bench_policy();
  std::vector<Instance> insts;
  for (int i = 0; i < 20; ++i)
    insts.push_back(generate_instance(case_scenario(1), static_cast<int>(state.range(0)), 500 + static_cast<uint64_t>(i)));
  std::vector<SchedulingGraph> graphs(insts.begin(), insts.end());
  size_t k = 0;
  double steps = 0;
  for (auto _ : state) {
    const Schedule s = policy->schedule(graphs[k++ % graphs.size()]);
    steps += static_cast<double>(s.observations.size());
  }
  state.counters["steps"] = steps / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DqnEpisode)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
