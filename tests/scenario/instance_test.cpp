#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/gsd.hpp"
#include "core/geometry/visibility.hpp"
#include "core/scenario/instance.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/instance_stats.hpp"
#include "core/scenario/profit.hpp"
#include "core/scenario/scenario_json.hpp"

namespace aeos {
namespace {

Scenario case_scenario(int k) {
  return load_scenario_file(std::string(AEOS_SOURCE_DIR) + "/scenarios/case" + std::to_string(k) + ".json");
}

TEST(Profit, Eq3AndEq5) {
  EXPECT_EQ(suitability(5e-15, 0.0, 5e-15, 0.25), 1);   // C_n^2 <= max is allowed
  EXPECT_EQ(suitability(5.1e-15, 0.0, 5e-15, 0.25), 0);
  EXPECT_EQ(suitability(1e-16, 0.25, 5e-15, 0.25), 0);  // delta < delta_max is strict
  EXPECT_EQ(suitability(1e-16, 0.2499, 5e-15, 0.25), 1);
  EXPECT_DOUBLE_EQ(observation_profit(0.5, 0.5, 1), 1.0);
  EXPECT_DOUBLE_EQ(observation_profit(0.5, 1.0, 1), 0.5);
  EXPECT_DOUBLE_EQ(observation_profit(0.5, 0.5, 0), 0.0);
}

TEST(Instance, SameSeedSameInstanceBitForBit) {
  const Scenario s;
  const Instance a = generate_instance(s, 60, 42), b = generate_instance(s, 60, 42);
  EXPECT_EQ(a, b);
  EXPECT_EQ(instance_to_text(a), instance_to_text(b));
  const Instance c = generate_instance(s, 60, 43);
  EXPECT_NE(a.targets, c.targets);
  EXPECT_NE(a.weather.clouds.seed, c.weather.clouds.seed);
}

TEST(Instance, JsonRoundTripIsExact) {
  const Instance a = generate_instance(case_scenario(4), 30, 7);
  const std::string text = instance_to_text(a);
  const Instance b = instance_from_json(parse_json_text(text, "mem"), "mem");
  EXPECT_EQ(a, b);
  EXPECT_EQ(instance_to_text(b), text);
}

TEST(Instance, JsonRoundTripHoldsAcrossCasesSeedsAndK) {
  for (int k = 1; k <= 4; ++k) {
    Scenario s = case_scenario(k);
    s.targets.candidates_per_window = 2 + k;
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      const Instance a = generate_instance(s, 60, seed);
      EXPECT_EQ(instance_from_json(parse_json_text(instance_to_text(a), "mem"), "mem"), a) << k << " " << seed;
    }
  }
}

TEST(Instance, WindowsFallInTableIRangeAndSpanTheObservationPeriod) {
  for (int k = 1; k <= 4; ++k) {
    const Scenario s = case_scenario(k);
    for (uint64_t seed : {1u, 2u, 3u}) {
      const Instance inst = generate_instance(s, 100, seed);
      const InstanceStats st = compute_stats(inst);
      EXPECT_GE(st.window_min_s, 18.0);
      EXPECT_LE(st.window_max_s, 185.0);
      EXPECT_GE(st.first_window_start_s, 0.0);
      EXPECT_LE(st.last_window_end_s, s.observation_period_s);
      // 100 uniform centres leave ~1 % of the period empty at each end on average.
      EXPECT_GT(st.last_window_end_s - st.first_window_start_s, 0.85 * s.observation_period_s) << k << " " << seed;
      for (size_t i = 1; i < inst.targets.size(); ++i)
        EXPECT_LE(inst.targets[i - 1].window.start_s, inst.targets[i].window.start_s);
    }
  }
}

TEST(Instance, EveryNodeIsConsistentWithItsTargetAndTheModel) {
  const Scenario s = case_scenario(3);
  const Instance inst = generate_instance(s, 80, 5);
  ASSERT_EQ(inst.nodes.size(), 80u * 3u);
  for (const Node& n : inst.nodes) {
    const Target& t = inst.targets[static_cast<size_t>(n.target)];
    EXPECT_GE(n.t_s, t.window.start_s);
    EXPECT_LE(n.t_s, t.window.end_s - s.targets.observation_duration_s);
    EXPECT_LE(n.off_nadir_deg, 45.0 + 1e-4);
    EXPECT_LE(std::abs(n.attitude.roll_deg), 45.0 + 1e-4);
    EXPECT_LE(std::abs(n.attitude.pitch_deg), 45.0 + 1e-4);
    EXPECT_LE(std::abs(n.attitude.yaw_deg), 90.0);
    EXPECT_DOUBLE_EQ(n.gsd_m, gsd_m(0.5, 600.0, n.off_nadir_deg));
    EXPECT_EQ(n.f, suitability(n.cn2, n.cloud_fraction, s.turbulence.cn2_max, s.imaging.delta_max));
    EXPECT_DOUBLE_EQ(n.profit, observation_profit(0.5, n.gsd_m, n.f));
    EXPECT_EQ(evaluate_node(s, inst.weather, t, n.n, n.t_s), n);
  }
  // The middle candidate is the sharpest: it sits at the closest approach.
  for (size_t i = 0; i < inst.targets.size(); ++i) {
    EXPECT_LT(inst.nodes[3 * i + 1].gsd_m, inst.nodes[3 * i].gsd_m);
    EXPECT_LT(inst.nodes[3 * i + 1].gsd_m, inst.nodes[3 * i + 2].gsd_m);
  }
}

TEST(Instance, CandidateCountFollowsK) {
  Scenario s;
  s.targets.candidates_per_window = 9;
  const Instance inst = generate_instance(s, 10, 1);
  EXPECT_EQ(inst.nodes.size(), 90u);
  EXPECT_EQ(inst.nodes[8].n, 8);
}

TEST(Instance, HarsherWeatherMeansFewerSuitableNodes) {
  const InstanceStats mild = compute_stats(generate_instance(case_scenario(1), 200, 9));
  const InstanceStats harsh = compute_stats(generate_instance(case_scenario(3), 200, 9));
  EXPECT_GT(mild.share_f1, harsh.share_f1 + 0.1);
  EXPECT_NEAR(mild.share_turbulence_blocked, 0.2, 0.07);
  EXPECT_NEAR(harsh.share_turbulence_blocked, 0.4, 0.07);
}

}  // namespace
}  // namespace aeos
