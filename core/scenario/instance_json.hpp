// Instance files (format tag "aeos-instance/1"): the scenario, N, the seed, the orbit, the weather
// layers, the targets with their windows and every candidate node. Doubles are written with
// round-trip precision, so a loaded instance equals the generated one exactly.
#pragma once
#include <string>

#include "core/scenario/instance.hpp"
#include "core/scenario/json_reader.hpp"

namespace aeos {

inline constexpr const char* kInstanceFormat = "aeos-instance/1";

Json instance_to_json(const Instance& inst);
/// The fields of one candidate node (also used for the observations of a schedule).
Json node_to_json(const Node& n);
std::string instance_to_text(const Instance& inst);

/// Reads and checks an instance; `file` names the source in error messages.
Instance instance_from_json(const Json& j, const std::string& file);
Instance load_instance_file(const std::string& path);

}  // namespace aeos
