// For fuzz_cli only: aeos_learn (LibTorch) is not built by clang 14, so "dqn" is registered as a
// scheduler that refuses to run. The argument fuzzer never runs a scheduler.
#include <stdexcept>

#include "core/learn/dqn.hpp"

namespace aeos {

void register_dqn_scheduler() {
  register_scheduler("dqn", [](const SchedulingGraph&, const SchedulerOptions&) -> Schedule {
    throw std::logic_error("fuzz_cli: the learned scheduler is not linked");
  });
}

}  // namespace aeos
