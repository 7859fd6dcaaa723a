// The scenarios compiled into the binary, so the CLI runs with no file at hand.
#pragma once
#include <string_view>

namespace aeos {

/// Text of scenarios/default.json as it was at build time.
std::string_view embedded_default_scenario_json();
/// Text of scenarios/caseK.json (K = 1..4, the paper's test cases); empty for any other K.
std::string_view embedded_case_scenario_json(int case_id);

}  // namespace aeos
