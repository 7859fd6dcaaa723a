// libFuzzer target: scenario text -> parse_json_text -> scenario_from_json, then (when valid) a
// small instance from it. Any exception other than InputError, or any sanitizer report, is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/errors.hpp"
#include "core/scenario/instance.hpp"
#include "core/scenario/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aeos::Json j = aeos::parse_json_text(text, "fuzz.json");
    const aeos::Scenario s = aeos::scenario_from_json(j, "fuzz.json");
    (void)aeos::scenario_to_json(s);
    (void)aeos::generate_instance(s, 3, 1);
  } catch (const aeos::InputError&) {
  }
  return 0;
}
