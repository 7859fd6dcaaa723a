#include <gtest/gtest.h>

#include "core/geometry/transition.hpp"
#include "core/schedule/environment.hpp"

namespace aeos {
namespace {

class EnvTest : public ::testing::Test {
 protected:
  Instance inst = generate_instance(Scenario{}, 40, 4);
  SchedulingGraph graph{inst};
};

TEST_F(EnvTest, EdgesAreExactlyEq4c) {
  const double d = inst.scenario.targets.observation_duration_s;
  for (int v = 0; v < graph.size(); ++v) {
    const Node& a = inst.nodes[static_cast<size_t>(v)];
    EXPECT_EQ(graph.start_successors().test(v), transition_time_s(kStartAttitude, a.attitude) <= a.t_s);
    for (int w = 0; w < graph.size(); ++w) {
      const Node& b = inst.nodes[static_cast<size_t>(w)];
      const bool edge = a.target != b.target && a.t_s + d + transition_time_s(a.attitude, b.attitude) <= b.t_s;
      EXPECT_EQ(graph.successors(v).test(w), edge) << v << " -> " << w;
    }
  }
}

TEST_F(EnvTest, EdgesAreTransitiveSoSuccessorsAreEverythingReachable) {
  for (int u = 0; u < graph.size(); ++u)
    graph.successors(u).for_each([&](int v) {
      graph.successors(v).for_each([&](int w) {
        if (inst.nodes[static_cast<size_t>(u)].target != inst.nodes[static_cast<size_t>(w)].target) {
          EXPECT_TRUE(graph.successors(u).test(w)) << u << " " << v << " " << w;
        }
      });
    });
}

TEST_F(EnvTest, StepRemovesTheTargetAndEverythingUnreachable) {
  Environment env(graph);
  EXPECT_EQ(env.last(), -1);
  EXPECT_EQ(env.available_mask(), graph.start_successors());
  const int first = env.available().front();
  const Node& n = inst.nodes[static_cast<size_t>(first)];
  const auto step = env.step(first);
  EXPECT_DOUBLE_EQ(step.reward, n.profit > 0 ? n.profit : env.config().penalty);
  EXPECT_EQ(env.last(), first);
  const auto [lo, hi] = graph.target_nodes(n.target);
  for (int v = lo; v < hi; ++v) EXPECT_FALSE(env.is_available(v));
  for (int v = 0; v < graph.size(); ++v)
    if (env.is_available(v)) {
      EXPECT_TRUE(graph.successors(first).test(v));
    }
  ASSERT_EQ(env.schedule().observations.size(), 1u);
  EXPECT_DOUBLE_EQ(env.schedule().observations[0].transition_s, transition_time_s(kStartAttitude, n.attitude));
  env.reset();
  EXPECT_EQ(env.available_mask(), graph.start_successors());
  EXPECT_TRUE(env.schedule().observations.empty());
}

TEST_F(EnvTest, PenaltyForSpoiledImagesAndFeatures) {
  Environment env(graph, EnvConfig{-0.5});
  for (int v : env.available()) {
    if (inst.nodes[static_cast<size_t>(v)].profit == 0.0) {
      EXPECT_DOUBLE_EQ(env.step(v).reward, -0.5);
      break;
    }
  }
  const auto f = node_features(inst, 1);
  EXPECT_FLOAT_EQ(f[0], static_cast<float>(0.5 / inst.nodes[1].gsd_m));
  EXPECT_FLOAT_EQ(f[1], static_cast<float>(inst.nodes[1].f));
  EXPECT_FLOAT_EQ(f[2], static_cast<float>(inst.nodes[1].t_s / 1623.79));
  EXPECT_GT(f[0], 0.5f);
  EXPECT_LE(f[0], 1.0f);
}

}  // namespace
}  // namespace aeos
