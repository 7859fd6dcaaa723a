// libFuzzer target: text -> a model file's aeos_meta record and the model manifest, as
// DqnPolicy::load and `aeos models --check` read them. Whatever parses must survive a round trip
// through its writer unchanged (the manifest is regenerated from the files and compared).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/io/errors.hpp"
#include "core/learn/model_meta.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  aeos::Json j;
  try {
    j = aeos::parse_json_text(text, "fuzz.json");
  } catch (const aeos::InputError&) {
    return 0;
  }
  try {
    const aeos::DqnModelInfo m = aeos::model_meta_from_json(j, "fuzz.json");
    if (!(aeos::model_meta_from_json(aeos::model_meta_to_json(m), "again") == m)) std::abort();
  } catch (const aeos::InputError&) {
  }
  try {
    const auto list = aeos::manifest_from_json(j, "fuzz.json");
    if (aeos::manifest_from_json(aeos::manifest_to_json(list), "again") != list) std::abort();
  } catch (const aeos::InputError&) {
  }
  return 0;
}
