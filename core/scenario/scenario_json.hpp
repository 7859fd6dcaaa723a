// Scenario files (format tag "aeos-scenario/1"): every key required, none unknown, each value
// checked for type and range, errors naming the file and the key.
#pragma once
#include <string>

#include "core/scenario/json_reader.hpp"
#include "core/scenario/scenario.hpp"

namespace aeos {

inline constexpr const char* kScenarioFormat = "aeos-scenario/1";

Json scenario_to_json(const Scenario& s);

/// Reads a scenario object (the whole file, or the "scenario" member of an instance). `file`
/// names the source in error messages; `path` is the key path of the object.
Scenario scenario_from_json(const Json& j, const std::string& file, const std::string& path = "");

/// Loads and validates a scenario file.
Scenario load_scenario_file(const std::string& path);

/// The embedded default scenario (scenarios/default.json at build time).
Scenario default_scenario();

/// The paper's test case K = 1..4 (scenarios/caseK.json at build time). Throws InputError otherwise.
Scenario case_scenario(int case_id);

}  // namespace aeos
