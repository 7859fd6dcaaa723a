// An independent check of a schedule against its instance, used by the tests for every scheduler:
// it recomputes everything from the model (not from the graph or the scheduler's own numbers).
#pragma once
#include <string>
#include <vector>

#include "core/schedule/schedule.hpp"

namespace aeos {

/// Every violation found, as sentences; empty when the schedule is feasible and its numbers true:
/// each capture inside its window (4b); consecutive captures separated by d + Delta t, with Delta t
/// recomputed from recomputed attitudes, the first one from the start attitude at t = 0 (4c); each
/// target at most once (4d); attitude, weather, f and profit equal to the model's at that time;
/// transition_s equal to eq. (1).
std::vector<std::string> check_schedule(const Instance& instance, const Schedule& schedule);

}  // namespace aeos
