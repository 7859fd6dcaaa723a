// Benchmarks of instance generation (issue 2 target: N = 100 with weather and all candidate
// nodes, median under 50 ms). Run: ./build/aeos_bench --benchmark_repetitions=10
#include <benchmark/benchmark.h>

#include "core/scenario/instance.hpp"
#include "core/scenario/placement.hpp"

namespace {

void BM_GenerateInstance(benchmark::State& state) {
  const aeos::Scenario s;
  uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(aeos::generate_instance(s, static_cast<int>(state.range(0)), seed++));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GenerateInstance)->Arg(40)->Arg(100)->Arg(400)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_PassWindow(benchmark::State& state) {
  const aeos::Scenario s;
  const aeos::LatLon p = aeos::offset_from_track(s.orbit, 800.0, 300.0);
  for (auto _ : state) benchmark::DoNotOptimize(aeos::pass_window(s.orbit, p, s.agility, 800.0, 300.0));
}
BENCHMARK(BM_PassWindow)->Unit(benchmark::kMicrosecond);

void BM_EvaluateNode(benchmark::State& state) {
  const aeos::Scenario s;
  const aeos::Instance inst = aeos::generate_instance(s, 10, 1);
  const aeos::Target& t = inst.targets[3];
  for (auto _ : state) benchmark::DoNotOptimize(aeos::evaluate_node(s, inst.weather, t, 0, t.window.start_s));
}
BENCHMARK(BM_EvaluateNode)->Unit(benchmark::kMicrosecond);

}  // namespace
