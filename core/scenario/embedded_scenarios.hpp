// The scenario compiled into the binary, so the CLI runs with no file at hand.
#pragma once
#include <string_view>

namespace aeos {

/// Text of scenarios/default.json as it was at build time.
std::string_view embedded_default_scenario_json();

}  // namespace aeos
