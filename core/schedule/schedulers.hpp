// Every scheduler behind one interface: a name, and a function from an instance (and its graph)
// to a schedule. The baselines of Sec. VI, a weather-aware greedy reference, and the exact optimum.
#pragma once
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/schedule/graph.hpp"
#include "core/schedule/schedule.hpp"

namespace aeos {

struct SchedulerOptions {
  double time_limit_s = 60.0;  ///< `exact`: past this, return the best schedule with bound and gap
  long long max_labels = 50'000'000;  ///< `exact`: memory guard (about 40 bytes a label)
  std::string model_path;             ///< `dqn`: model file (empty: the shipped default)
  /// When set and true, long solvers (`exact`) stop and throw Cancelled (the studio's cancel button).
  const std::atomic<bool>* cancel = nullptr;
};

/// A run stopped by SchedulerOptions::cancel; it returns no schedule.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

/// MaxResolution (Sec. VI): each target only at the middle of its window (its sharpest view);
/// targets are inserted in order of that sharpness, best first, wherever they fit into the
/// time-ordered sequence. Weather is ignored when choosing.
Schedule schedule_max_resolution(const SchedulingGraph& graph);

/// MaxTargets (Sec. VI, after Pralet & Verfaillie 2013): targets in ascending order of window
/// start, each captured at the earliest feasible time in its window (any time, not only the
/// candidate nodes) or skipped. Resolution and weather are ignored when choosing.
Schedule schedule_max_targets(const SchedulingGraph& graph);

/// Weather-aware greedy reference: from the last observation, take the available node with the
/// largest profit per second consumed (waiting + slew + capture); never a node of profit 0.
Schedule schedule_greedy(const SchedulingGraph& graph);

class Environment;
/// The greedy rule from wherever `env` stands until nothing useful is left (exact's completion of
/// a search stopped at its limit).
void greedy_complete(Environment& env);

/// The optimum of eq. (4) over the candidate nodes (see exact.cpp).
Schedule schedule_exact(const SchedulingGraph& graph, const SchedulerOptions& options = {});

/// Names accepted by run_scheduler, in display order (built-ins, then registered ones).
std::vector<std::string> scheduler_names();

/// Adds a scheduler defined outside this module (the learned one lives in core/learn, which
/// depends on this module, not the other way round).
using SchedulerFn = std::function<Schedule(const SchedulingGraph&, const SchedulerOptions&)>;
void register_scheduler(const std::string& name, SchedulerFn fn);

/// Runs a scheduler by name; throws InputError for an unknown name (listing the known ones).
Schedule run_scheduler(const std::string& name, const SchedulingGraph& graph, const SchedulerOptions& options = {});

}  // namespace aeos
