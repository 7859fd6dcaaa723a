// libFuzzer target: schedule text -> schedule_from_json against a fixed small generated instance
// (default scenario, N = 5, seed 1), then the independent check and the metrics, as `aeos check`.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/errors.hpp"
#include "core/scenario/instance.hpp"
#include "core/scenario/scenario_json.hpp"
#include "core/schedule/check.hpp"
#include "core/schedule/metrics.hpp"
#include "core/schedule/schedule_json.hpp"

namespace {
const aeos::Instance& instance() {
  static const aeos::Instance inst = aeos::generate_instance(aeos::default_scenario(), 5, 1);
  return inst;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aeos::Json j = aeos::parse_json_text(text, "fuzz.json");
    const aeos::Schedule s = aeos::schedule_from_json(j, "fuzz.json", instance());
    (void)aeos::check_schedule(instance(), s);
    (void)aeos::compute_metrics(s, aeos::MetricsConfig{100.0}, std::nullopt);
  } catch (const aeos::InputError&) {
  }
  return 0;
}
