// libFuzzer target: instance text -> instance_from_json; a loaded instance then goes through what
// `aeos inspect` and `aeos schedule --algo greedy` do with it (stats, graph, scheduler, check).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/errors.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/instance_stats.hpp"
#include "core/schedule/check.hpp"
#include "core/schedule/graph.hpp"
#include "core/schedule/schedulers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aeos::Json j = aeos::parse_json_text(text, "fuzz.json");
    const aeos::Instance inst = aeos::instance_from_json(j, "fuzz.json");
    (void)aeos::compute_stats(inst);
    if (inst.nodes.size() <= 400) {
      const aeos::SchedulingGraph graph(inst);
      const aeos::Schedule s = aeos::schedule_greedy(graph);
      (void)aeos::check_schedule(inst, s);
      (void)aeos::schedule_max_targets(graph);
      (void)aeos::schedule_max_resolution(graph);
    }
  } catch (const aeos::InputError&) {
  }
  return 0;
}
