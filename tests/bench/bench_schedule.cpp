// Benchmarks of the scheduling layer (issue 3): graph construction, environment steps and
// episodes, and `exact` on case 4 (the most congested) and as N and K grow at case 4's density.
// Run: ./build/aeos_bench --benchmark_filter='Graph|Env|Exact'
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/eval/evaluation.hpp"
#include "core/geometry/constants.hpp"
#include "core/schedule/environment.hpp"
#include "core/schedule/schedulers.hpp"
#include "core/scenario/scenario_json.hpp"

namespace {

using namespace aeos;

// Case 4 stretched to N targets at its density (100 targets per 977.95 s), centred on the node.
Scenario case4_at_density(int n) {
  Scenario s = case_scenario(4);
  s.observation_period_s = 977.95 * n / 100.0;
  s.orbit.arg_latitude0_deg = -rad_to_deg(mean_motion_rad_s(s.orbit.altitude_km) * s.observation_period_s / 2.0);
  return s;
}

void BM_GraphBuild(benchmark::State& state) {
  const Instance inst = generate_instance(case_scenario(1), static_cast<int>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(SchedulingGraph(inst));
}
BENCHMARK(BM_GraphBuild)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond);

void BM_EnvStep(benchmark::State& state) {
  const Instance inst = generate_instance(case_scenario(1), 100, 1);
  const SchedulingGraph g(inst);
  Environment env(g);
  for (auto _ : state) {
    if (env.done()) {
      state.PauseTiming();
      env.reset();
      state.ResumeTiming();
    }
    int first = -1;
    env.available_mask().for_each([&](int v) { if (first < 0) first = v; });
    benchmark::DoNotOptimize(env.step(first));
  }
}
BENCHMARK(BM_EnvStep)->Unit(benchmark::kNanosecond);

// A full episode on N = 100 taking always the earliest available node: the longest episodes the
// environment sees (a random policy jumps ahead and ends after a handful of steps).
void BM_EnvEpisodeEarliestFirst(benchmark::State& state) {
  const Instance inst = generate_instance(case_scenario(1), 100, 1);
  const SchedulingGraph g(inst);
  Environment env(g);
  long steps = 0;
  for (auto _ : state) {
    env.reset();
    while (!env.done()) {
      int pick = -1;
      env.available_mask().for_each([&](int v) {
        if (pick < 0 || inst.nodes[static_cast<size_t>(v)].t_s < inst.nodes[static_cast<size_t>(pick)].t_s) pick = v;
      });
      env.step(pick);
      ++steps;
    }
  }
  state.counters["steps/episode"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_EnvEpisodeEarliestFirst)->Unit(benchmark::kMicrosecond);

void BM_GreedyScheduler(benchmark::State& state) {
  const Instance inst = generate_instance(case_scenario(1), 100, 1);
  const SchedulingGraph g(inst);
  for (auto _ : state) benchmark::DoNotOptimize(schedule_greedy(g));
}
BENCHMARK(BM_GreedyScheduler)->Unit(benchmark::kMicrosecond);

// exact over the 200 evaluation instances of case 4, N = 100 (time per instance).
void BM_ExactCase4N100(benchmark::State& state) {
  std::vector<Instance> insts;
  for (int i = 0; i < 200; ++i) insts.push_back(generate_instance(case_scenario(4), 100, evaluation_seed(4, 100, i)));
  std::vector<SchedulingGraph> graphs(insts.begin(), insts.end());
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(schedule_exact(graphs[k++ % graphs.size()]));
}
BENCHMARK(BM_ExactCase4N100)->Unit(benchmark::kMicrosecond);

// Growth with N (case 4 density) and K: time, labels created, and label memory.
void BM_ExactScaling(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  Scenario s = case4_at_density(n);
  s.targets.candidates_per_window = k;
  std::vector<Instance> insts;
  for (int i = 0; i < 5; ++i) insts.push_back(generate_instance(s, n, 100 + static_cast<uint64_t>(i)));
  std::vector<SchedulingGraph> graphs(insts.begin(), insts.end());
  size_t idx = 0;
  double labels = 0, proven = 0, runs = 0;
  for (auto _ : state) {
    const Schedule r = schedule_exact(graphs[idx++ % graphs.size()]);
    labels += static_cast<double>(r.report.labels);
    proven += r.report.proven_optimal;
    ++runs;
  }
  state.counters["labels"] = labels / runs;
  state.counters["label_MB"] = labels / runs * 48.0 / 1e6;  // label + its set, upper estimate
  state.counters["proven"] = proven / runs;
}
BENCHMARK(BM_ExactScaling)
    ->ArgsProduct({{50, 100, 200, 400}, {3}})
    ->ArgsProduct({{100}, {1, 3, 5, 7, 9}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
