#include "core/schedule/schedulers.hpp"

#include <mutex>
#include <utility>

#include "core/io/errors.hpp"

namespace aeos {

namespace {

struct Registry {
  std::mutex mutex;
  std::vector<std::pair<std::string, SchedulerFn>> extra;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::vector<std::string> scheduler_names() {
  std::vector<std::string> names = {"max-resolution", "max-targets", "greedy", "exact"};
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& [name, fn] : r.extra) names.push_back(name);
  return names;
}

void register_scheduler(const std::string& name, SchedulerFn fn) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (auto& [n, f] : r.extra)
    if (n == name) {
      f = std::move(fn);
      return;
    }
  r.extra.emplace_back(name, std::move(fn));
}

Schedule run_scheduler(const std::string& name, const SchedulingGraph& graph, const SchedulerOptions& options) {
  if (name == "max-resolution") return schedule_max_resolution(graph);
  if (name == "max-targets") return schedule_max_targets(graph);
  if (name == "greedy") return schedule_greedy(graph);
  if (name == "exact") return schedule_exact(graph, options);
  SchedulerFn extra;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const auto& [n, f] : r.extra)
      if (n == name) extra = f;
  }
  if (extra) return extra(graph, options);
  std::string known;
  for (const std::string& n : scheduler_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace aeos
