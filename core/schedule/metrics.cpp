#include "core/schedule/metrics.hpp"

namespace aeos {

ScheduleMetrics compute_metrics(const Schedule& s, const MetricsConfig& config, std::optional<double> optimum) {
  ScheduleMetrics m;
  for (const Observation& o : s.observations) {
    m.profit += o.node.profit;
    m.manoeuvre_s += o.transition_s;
    if (o.node.profit > 0.0) {
      ++m.n_useful;
    } else {
      ++m.discarded;
      m.wasted_manoeuvre_s += o.transition_s;
    }
  }
  m.n_scheduled = static_cast<int>(s.observations.size());
  if (m.n_scheduled > 0) {
    m.precision = static_cast<double>(m.n_useful) / m.n_scheduled;
    m.discarded_pct = 100.0 * m.discarded / m.n_scheduled;
  }
  m.wasted_energy_j = m.wasted_manoeuvre_s * config.slew_power_w;
  m.optimum = optimum;
  if (optimum && *optimum > 0.0) m.profit_pct_of_optimum = 100.0 * m.profit / *optimum;
  else if (optimum) m.profit_pct_of_optimum = 100.0;
  return m;
}

}  // namespace aeos
