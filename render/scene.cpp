// Scene: what a frame shows, derived from the core state without GL.
#include "render/scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/attitude.hpp"
#include "core/geometry/constants.hpp"
#include "core/geometry/orbit.hpp"

namespace aeos::render {

const char* target_state_name(TargetState s) {
  switch (s) {
    case TargetState::kWaiting: return "waiting";
    case TargetState::kInWindow: return "in its window";
    case TargetState::kScheduled: return "scheduled";
    case TargetState::kUseful: return "imaged, useful";
    case TargetState::kDiscarded: return "imaged, discarded (clouds/turbulence)";
    case TargetState::kMissed: return "missed";
  }
  return "?";
}

uint32_t target_state_color(const Palette& p, TargetState s) {
  switch (s) {
    case TargetState::kWaiting: return p.waiting;
    case TargetState::kInWindow: return p.in_window;
    case TargetState::kScheduled: return p.scheduled;
    case TargetState::kUseful: return p.useful;
    case TargetState::kDiscarded: return p.discarded;
    case TargetState::kMissed: return p.missed;
  }
  return p.text;
}

Scene::Scene(const Instance& instance, const Schedule& schedule, SceneOptions options)
    : instance_(&instance), schedule_(&schedule), options_(std::move(options)) {
  order_.assign(instance.targets.size(), -1);
  for (size_t k = 0; k < schedule.observations.size(); ++k) {
    const int i = schedule.observations[k].node.target;
    if (i >= 0 && i < instance.n_targets()) order_[static_cast<size_t>(i)] = static_cast<int>(k);
  }
  target_km_.reserve(instance.targets.size());
  for (const Target& tg : instance.targets) target_km_.push_back(strip_km_of(instance.weather.frame, tg.center));
}

TargetState Scene::state_at(int target, double t_s) const {
  const int k = order_[static_cast<size_t>(target)];
  if (k >= 0) {
    const Observation& o = schedule_->observations[static_cast<size_t>(k)];
    if (t_s < o.node.t_s) return TargetState::kScheduled;
    return o.node.profit > 0.0 ? TargetState::kUseful : TargetState::kDiscarded;
  }
  const Window& w = instance_->targets[static_cast<size_t>(target)].window;
  if (t_s < w.start_s) return TargetState::kWaiting;
  if (t_s <= w.end_s) return TargetState::kInWindow;
  return TargetState::kMissed;
}

ScheduleMetrics Scene::metrics_at(double t_s) const {
  Schedule prefix;
  prefix.algorithm = schedule_->algorithm;
  for (const Observation& o : schedule_->observations)
    if (o.node.t_s <= t_s) prefix.observations.push_back(o);
  return compute_metrics(prefix, MetricsConfig{options_.slew_power_w});
}

double Scene::t_end_s() const { return instance_->scenario.observation_period_s; }

StripKm Scene::satellite_strip_km(double t_s) const {
  return strip_km_of(instance_->weather.frame, state_ecef(instance_->scenario.orbit, t_s).r_km);
}

LatLon Scene::satellite_latlon(double t_s) const { return subsatellite_point(instance_->scenario.orbit, t_s); }

StripView Scene::zoom_view(const SceneLayout& layout, double t_s) const {
  StripView v;
  v.rect = layout.zoom;
  v.center = satellite_strip_km(t_s);
  v.km_per_px = layout.zoom_km_per_px();
  return v;
}

std::vector<StripKm> Scene::field_of_regard(double t_s) const {
  const Scenario& sc = instance_->scenario;
  const OrbitState eci = state_eci(sc.orbit, t_s);
  const OrbitalFrame o = orbital_frame(eci);
  const Mat3 to_ecef = dcm_ecef_from_eci(t_s);
  const double r = eci.r_km.norm();
  const double horizon = std::asin(kEarthRadiusKm / r) - 1e-3;
  const double cone = std::min(deg_to_rad(sc.agility.off_nadir_max_deg), horizon);
  const double roll_max = deg_to_rad(sc.agility.roll_max_deg), pitch_max = deg_to_rad(sc.agility.pitch_max_deg);
  auto boresight = [](double gamma, double alpha) {
    return Vec3(std::sin(gamma) * std::cos(alpha), std::sin(gamma) * std::sin(alpha), std::cos(gamma));
  };
  auto feasible = [&](const Vec3& b) {
    const double pitch = std::asin(std::clamp(b.x(), -1.0, 1.0));
    const double roll = std::atan2(-b.y(), b.z());
    return std::abs(roll) <= roll_max && std::abs(pitch) <= pitch_max;
  };
  constexpr int kPoints = 72;
  std::vector<StripKm> out;
  out.reserve(kPoints);
  for (int k = 0; k < kPoints; ++k) {
    const double alpha = 2.0 * kPi * k / kPoints;
    double lo = 0.0, hi = cone;
    if (!feasible(boresight(hi, alpha))) {
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (feasible(boresight(mid, alpha)) ? lo : hi) = mid;
      }
    } else {
      lo = hi;
    }
    const Vec3 b = boresight(lo, alpha);
    const Vec3 d = (b.x() * o.x + b.y() * o.y + b.z() * o.z).normalized();
    // First intersection of r + tau d with the Earth sphere.
    const double pd = eci.r_km.dot(d);
    const double disc = pd * pd - eci.r_km.squaredNorm() + kEarthRadiusKm * kEarthRadiusKm;
    const double tau = -pd - std::sqrt(std::max(0.0, disc));
    out.push_back(strip_km_of(instance_->weather.frame, to_ecef * (eci.r_km + tau * d)));
  }
  return out;
}

}  // namespace aeos::render
