// Every scheduler against the independent check, exact against everything else and against brute
// force, on many random instances across the paper's four cases.
#include <gtest/gtest.h>

#include <functional>

#include "core/io/errors.hpp"
#include "core/schedule/check.hpp"
#include "core/schedule/environment.hpp"
#include "core/schedule/metrics.hpp"
#include "core/schedule/schedulers.hpp"
#include "core/scenario/scenario_json.hpp"
#include "core/util/rng.hpp"

namespace aeos {
namespace {

Scenario case_scenario(int k) {
  return load_scenario_file(std::string(AEOS_SOURCE_DIR) + "/scenarios/case" + std::to_string(k) + ".json");
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

// Best profit over every elementary time-ordered sequence of nodes, by depth-first enumeration
// straight from eq. (4), zero-profit nodes included.
double brute_force_optimum(const SchedulingGraph& g) {
  const auto& nodes = g.instance().nodes;
  std::vector<char> used(g.instance().targets.size(), 0);
  double best = 0.0;
  std::function<void(int, double)> dfs = [&](int last, double profit) {
    best = std::max(best, profit);
    for (int w = 0; w < g.size(); ++w) {
      const Node& n = nodes[static_cast<size_t>(w)];
      if (used[static_cast<size_t>(n.target)]) continue;
      const bool ok = last < 0 ? reachable_from_start(n)
                               : can_follow(nodes[static_cast<size_t>(last)], n,
                                            g.instance().scenario.targets.observation_duration_s);
      if (!ok) continue;
      used[static_cast<size_t>(n.target)] = 1;
      dfs(w, profit + n.profit);
      used[static_cast<size_t>(n.target)] = 0;
    }
  };
  dfs(-1, 0.0);
  return best;
}

TEST(Schedulers, EveryOutputPassesTheIndependentCheckAndExactIsBest) {
  // 4 cases x 10 sizes (10..100) x 13 seeds = 520 instances.
  int instances = 0;
  for (int c = 1; c <= 4; ++c) {
    const Scenario s = case_scenario(c);
    for (int n = 10; n <= 100; n += 10) {
      for (uint64_t seed = 1; seed <= 13; ++seed, ++instances) {
        const Instance inst = generate_instance(s, n, 7000 + seed);
        const SchedulingGraph g(inst);
        const Schedule exact = schedule_exact(g);
        ASSERT_TRUE(exact.report.proven_optimal);
        for (const std::string& name : scheduler_names()) {
          const Schedule sch = run_scheduler(name, g);
          const auto errors = check_schedule(inst, sch);
          ASSERT_TRUE(errors.empty()) << name << " case " << c << " N " << n << " seed " << seed << "\n" << join(errors);
          if (name != "max-targets") {  // the only one that leaves the candidate grid
            EXPECT_LE(sch.total_profit(), exact.total_profit() + 1e-9) << name << " " << c << " " << n << " " << seed;
          }
        }
        EXPECT_NEAR(*exact.report.upper_bound, exact.total_profit(), 1e-12);
      }
    }
  }
  EXPECT_GE(instances, 500);
}

TEST(Schedulers, ExactEqualsBruteForceOnSmallInstances) {
  for (int c = 1; c <= 4; ++c) {
    Scenario s = case_scenario(c);
    // Squeeze small instances into a short period so that their windows overlap and conflict.
    s.observation_period_s = 400.0;
    for (int n = 2; n <= 8; ++n) {
      for (uint64_t seed = 1; seed <= 6; ++seed) {
        const Instance inst = generate_instance(s, n, seed);
        const SchedulingGraph g(inst);
        EXPECT_NEAR(schedule_exact(g).total_profit(), brute_force_optimum(g), 1e-9) << c << " " << n << " " << seed;
      }
    }
  }
}

TEST(Schedulers, RandomEnvironmentEpisodesAreFeasible) {
  Rng rng(5);
  for (int c = 1; c <= 4; ++c) {
    const Instance inst = generate_instance(case_scenario(c), 60, 3);
    const SchedulingGraph g(inst);
    Environment env(g);
    for (int ep = 0; ep < 25; ++ep) {
      env.reset();
      double reward = 0.0;
      while (!env.done()) {
        const auto a = env.available();
        reward += env.step(a[static_cast<size_t>(rng.uniform01() * static_cast<double>(a.size()))]).reward;
      }
      const auto errors = check_schedule(inst, env.schedule());
      ASSERT_TRUE(errors.empty()) << join(errors);
      EXPECT_DOUBLE_EQ(reward, env.total_reward());
    }
  }
}

TEST(Schedulers, UnknownNameListsTheKnownOnes) {
  const Instance inst = generate_instance(Scenario{}, 5, 1);
  const SchedulingGraph g(inst);
  try {
    run_scheduler("dijkstra", g);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown algorithm 'dijkstra' (known: max-resolution, max-targets, greedy, exact)");
  }
}

TEST(Schedulers, ExactUnderATinyTimeLimitReturnsAFeasibleScheduleWithAValidBound) {
  const Instance inst = generate_instance(case_scenario(2), 100, 77);
  const SchedulingGraph g(inst);
  const Schedule full = schedule_exact(g);
  SchedulerOptions tight;
  tight.time_limit_s = 0.0;
  const Schedule cut = schedule_exact(g, tight);
  EXPECT_TRUE(check_schedule(inst, cut).empty());
  ASSERT_TRUE(cut.report.upper_bound);
  EXPECT_LE(cut.total_profit(), full.total_profit() + 1e-9);
  EXPECT_GE(*cut.report.upper_bound, full.total_profit() - 1e-9);
  EXPECT_NE(cut.report.stopped.find("stopped at its time limit (0 s) after 0 of"), std::string::npos) << cut.report.stopped;
  EXPECT_TRUE(full.report.stopped.empty());
}

TEST(Schedulers, ExactStoppedPartwayIsFeasibleNoWorseThanGreedyAndItsBoundHoldsTheOptimum) {
  // The label budget stops the search at a reproducible point (the clock would not). Whatever the
  // point, the bound must hold the true optimum and the schedule must be feasible and no worse
  // than greedy's; the bound must tighten as the budget grows.
  for (uint64_t seed : {5u, 6u, 7u}) {
    const Instance inst = generate_instance(case_scenario(1), 80, seed);
    const SchedulingGraph g(inst);
    const Schedule full = schedule_exact(g);
    ASSERT_TRUE(full.report.proven_optimal);
    const double greedy = schedule_greedy(g).total_profit();
    double last_bound = 1e300;
    for (long long budget : {0LL, 50LL, 500LL, 5000LL}) {
      SchedulerOptions o;
      o.max_labels = budget;
      const Schedule cut = schedule_exact(g, o);
      SCOPED_TRACE("seed " + std::to_string(seed) + " budget " + std::to_string(budget));
      EXPECT_TRUE(check_schedule(inst, cut).empty());
      EXPECT_GE(cut.total_profit(), greedy - 1e-12);
      EXPECT_LE(cut.total_profit(), full.total_profit() + 1e-9);
      ASSERT_TRUE(cut.report.upper_bound);
      EXPECT_GE(*cut.report.upper_bound, full.total_profit() - 1e-9);
      EXPECT_LE(*cut.report.upper_bound, last_bound + 1e-9);
      last_bound = *cut.report.upper_bound;
      if (budget <= 50) {
        ASSERT_FALSE(cut.report.stopped.empty());  // these really stop partway
      }
      if (cut.report.stopped.empty()) {
        EXPECT_TRUE(cut.report.proven_optimal);
        EXPECT_NEAR(cut.total_profit(), full.total_profit(), 1e-9);
      } else {
        EXPECT_NE(cut.report.stopped.find("stopped at its label budget"), std::string::npos) << cut.report.stopped;
        EXPECT_EQ(cut.report.proven_optimal, cut.total_profit() >= *cut.report.upper_bound - 1e-9);
      }
    }
  }
}

TEST(Schedulers, BaselinesFollowTheirRules) {
  const Instance inst = generate_instance(case_scenario(1), 80, 21);
  const SchedulingGraph g(inst);
  // MaxResolution only ever uses the middle candidate.
  for (const Observation& o : schedule_max_resolution(g).observations) EXPECT_EQ(o.node.n, 1);
  // MaxTargets captures more targets than the others, and never later than needed: each capture is
  // at its window start or right after the previous slew.
  const Schedule mt = schedule_max_targets(g);
  const Schedule mr = schedule_max_resolution(g);
  EXPECT_GE(mt.observations.size(), mr.observations.size());
  double free_s = 0.0;
  for (const Observation& o : mt.observations) {
    const Window& w = inst.targets[static_cast<size_t>(o.node.target)].window;
    const double earliest = std::max(w.start_s, free_s + o.transition_s);
    EXPECT_NEAR(o.node.t_s, earliest, 1e-5);
    free_s = o.node.t_s + inst.scenario.targets.observation_duration_s;
  }
  // Greedy never takes an image it knows to be spoiled.
  for (const Observation& o : schedule_greedy(g).observations) EXPECT_GT(o.node.profit, 0.0);
}

TEST(Metrics, CountsDiscardedImagesAndWastedManoeuvres) {
  Schedule s;
  Observation good, bad;
  good.node.profit = 0.8, good.transition_s = 20.0;
  bad.node.profit = 0.0, bad.transition_s = 30.0;
  s.observations = {good, bad, good, bad};
  const ScheduleMetrics m = compute_metrics(s, MetricsConfig{50.0}, 3.2);
  EXPECT_DOUBLE_EQ(m.profit, 1.6);
  EXPECT_EQ(m.n_scheduled, 4);
  EXPECT_EQ(m.n_useful, 2);
  EXPECT_DOUBLE_EQ(m.precision, 0.5);
  EXPECT_EQ(m.discarded, 2);
  EXPECT_DOUBLE_EQ(m.discarded_pct, 50.0);
  EXPECT_DOUBLE_EQ(m.manoeuvre_s, 100.0);
  EXPECT_DOUBLE_EQ(m.wasted_manoeuvre_s, 60.0);
  EXPECT_DOUBLE_EQ(m.wasted_energy_j, 3000.0);
  EXPECT_DOUBLE_EQ(*m.profit_pct_of_optimum, 50.0);
  EXPECT_EQ(compute_metrics(Schedule{}).precision, 0.0);
}

}  // namespace
}  // namespace aeos

namespace aeos {
namespace {

// Regression (fuzz_instance): schedule_max_resolution read inst.nodes[-1] for a target without
// candidate nodes. The loader now refuses such instances; the schedulers skip the target anyway.
TEST(Schedulers, TargetsWithoutCandidatesAreSkippedNotRead) {
  Instance inst = generate_instance(Scenario{}, 6, 2);
  inst.nodes.erase(inst.nodes.begin() + 12, inst.nodes.end());  // targets 4 and 5 lose their nodes
  const SchedulingGraph graph(inst);
  for (const std::string algo : {"max-resolution", "max-targets", "greedy", "exact"}) {
    const Schedule s = run_scheduler(algo, graph);
    // max-targets picks its own capture times (node -1), not candidates, so it may take them.
    if (algo != "max-targets") {
      for (const Observation& o : s.observations) EXPECT_LT(o.node.target, 4) << algo;
    }
    EXPECT_TRUE(check_schedule(inst, s).empty()) << algo << "\n" << join(check_schedule(inst, s));
  }
}

}  // namespace
}  // namespace aeos
