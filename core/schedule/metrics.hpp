// The paper's evaluation metrics (Sec. VI) of one schedule.
#pragma once
#include <optional>

#include "core/schedule/schedule.hpp"

namespace aeos {

struct MetricsConfig {
  /// Power drawn while slewing (W): energy = manoeuvre time x power (the paper quantifies energy
  /// "per unit of attitude transition time", after Wang et al. 2021). Reductions in % do not
  /// depend on it.
  double slew_power_w = 100.0;
};

struct ScheduleMetrics {
  double profit = 0.0;             ///< eq. (4a)
  int n_scheduled = 0;             ///< N_sch
  int n_useful = 0;                ///< N'_sch, observations with profit > 0
  double precision = 0.0;          ///< N'_sch / N_sch (0 for an empty schedule)
  int discarded = 0;               ///< N_sch - N'_sch: images spoiled by clouds or turbulence
  double discarded_pct = 0.0;      ///< of N_sch
  double manoeuvre_s = 0.0;        ///< total slew time
  double wasted_manoeuvre_s = 0.0; ///< slew time into discarded images
  double wasted_energy_j = 0.0;    ///< wasted_manoeuvre_s x slew power
  std::optional<double> optimum;   ///< the exact optimum, when known
  std::optional<double> profit_pct_of_optimum;
};

ScheduleMetrics compute_metrics(const Schedule& s, const MetricsConfig& config = {},
                                std::optional<double> optimum = std::nullopt);

}  // namespace aeos
