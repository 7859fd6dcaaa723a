// Schedule files (format tag "aeos-schedule/1") and CSV export. A schedule names the instance it
// belongs to by a fingerprint of the instance file's canonical text, so it cannot be applied to
// another instance by mistake.
#pragma once
#include <optional>
#include <string>

#include "core/scenario/json_reader.hpp"
#include "core/schedule/metrics.hpp"
#include "core/schedule/schedule.hpp"

namespace aeos {

inline constexpr const char* kScheduleFormat = "aeos-schedule/1";

/// FNV-1a 64 of the instance's canonical JSON text, as 16 hex digits.
std::string instance_fingerprint(const Instance& instance);

Json schedule_to_json(const Instance& instance, const Schedule& s, const ScheduleMetrics& m);
std::string schedule_to_csv(const Schedule& s);

/// Reads a schedule and checks that it belongs to `instance` (fingerprint, targets, format).
/// The observations' numbers are read as written; check_schedule() verifies them.
Schedule schedule_from_json(const Json& j, const std::string& file, const Instance& instance);
Schedule load_schedule_file(const std::string& path, const Instance& instance);

}  // namespace aeos
