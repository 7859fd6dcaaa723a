#include "core/schedule/schedulers.hpp"

#include "core/io/errors.hpp"

namespace aeos {

const std::vector<std::string>& scheduler_names() {
  static const std::vector<std::string> names = {"max-resolution", "max-targets", "greedy", "exact"};
  return names;
}

Schedule run_scheduler(const std::string& name, const SchedulingGraph& graph, const SchedulerOptions& options) {
  if (name == "max-resolution") return schedule_max_resolution(graph);
  if (name == "max-targets") return schedule_max_targets(graph);
  if (name == "greedy") return schedule_greedy(graph);
  if (name == "exact") return schedule_exact(graph, options);
  std::string known;
  for (const std::string& n : scheduler_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace aeos
