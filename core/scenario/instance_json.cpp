#include "core/scenario/instance_json.hpp"

#include <cmath>

#include "core/geometry/orbit.hpp"
#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/scenario/scenario_json.hpp"

namespace aeos {

namespace {

Json vec_to_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Vec3 vec_from_json(JsonObjectReader& r, const char* key) {
  const Json& a = r.array(key);
  if (a.size() != 3) r.fail(key, "expected 3 numbers, got " + std::to_string(a.size()));
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>())) r.fail(key, "expected 3 finite numbers");
    v[i] = a[i].get<double>();
  }
  if (std::abs(v.norm() - 1.0) > 1e-9) r.fail(key, "expected a unit vector");
  return v;
}

}  // namespace

Json node_to_json(const Node& n) {
  return {{"target", n.target},
          {"n", n.n},
          {"t_s", n.t_s},
          {"roll_deg", n.attitude.roll_deg},
          {"pitch_deg", n.attitude.pitch_deg},
          {"yaw_deg", n.attitude.yaw_deg},
          {"off_nadir_deg", n.off_nadir_deg},
          {"gsd_m", n.gsd_m},
          {"cloud_fraction", n.cloud_fraction},
          {"cn2", n.cn2},
          {"f", n.f},
          {"profit", n.profit}};
}

Json instance_to_json(const Instance& inst) {
  Json j;
  j["format"] = kInstanceFormat;
  j["scenario"] = scenario_to_json(inst.scenario);
  j["n_targets"] = inst.n_targets();
  j["seed"] = inst.seed;
  const double alt = inst.scenario.orbit.altitude_km;
  // Derived, for readers that do not want to re-implement the orbit; checked on load.
  j["orbit"] = {{"radius_km", orbit_radius_km(alt)}, {"period_s", orbit_period_s(alt)}};
  j["weather"] = {{"frame",
                   {{"x_ref", vec_to_json(inst.weather.frame.x_ref)},
                    {"y_ref", vec_to_json(inst.weather.frame.y_ref)},
                    {"pole", vec_to_json(inst.weather.frame.pole)}}},
                  {"cloud_seed", inst.weather.clouds.seed},
                  {"turbulence_seed", inst.weather.turbulence.seed}};
  Json targets = Json::array();
  for (const Target& t : inst.targets) {
    targets.push_back({{"id", t.id},
                       {"lat_deg", t.center.lat_deg},
                       {"lon_deg", t.center.lon_deg},
                       {"window_start_s", t.window.start_s},
                       {"window_end_s", t.window.end_s}});
  }
  j["targets"] = std::move(targets);
  Json nodes = Json::array();
  for (const Node& n : inst.nodes) nodes.push_back(node_to_json(n));
  j["nodes"] = std::move(nodes);
  return j;
}

std::string instance_to_text(const Instance& inst) { return instance_to_json(inst).dump(1) + "\n"; }

Instance instance_from_json(const Json& j, const std::string& file) {
  JsonObjectReader r(j, file, "");
  const std::string format = r.string("format");
  if (format != kInstanceFormat)
    r.fail("format", "'" + format + "' is not a format this build reads (expected '" + kInstanceFormat + "')");

  Instance inst;
  inst.scenario = scenario_from_json(r.any("scenario"), file, "scenario");
  const Scenario& s = inst.scenario;
  const auto n_targets = static_cast<int>(r.integer("n_targets", 1, kMaxTargets));
  inst.seed = r.unsigned_integer("seed");
  {
    JsonObjectReader o = r.object("orbit");
    const double alt = s.orbit.altitude_km;
    if (std::abs(o.number("radius_km") - orbit_radius_km(alt)) > 1e-6)
      o.fail("radius_km", "does not match scenario.orbit.altitude_km");
    if (std::abs(o.number("period_s") - orbit_period_s(alt)) > 1e-6)
      o.fail("period_s", "does not match scenario.orbit.altitude_km");
    o.finish();
  }
  {
    JsonObjectReader w = r.object("weather");
    JsonObjectReader fr = w.object("frame");
    StripFrame frame{vec_from_json(fr, "x_ref"), vec_from_json(fr, "y_ref"), vec_from_json(fr, "pole")};
    fr.finish();
    const uint64_t cloud_seed = w.unsigned_integer("cloud_seed");
    const uint64_t turbulence_seed = w.unsigned_integer("turbulence_seed");
    w.finish();
    inst.weather = make_weather(s, cloud_seed, turbulence_seed);
    inst.weather.frame = frame;
  }

  const Json& targets = r.array("targets");
  if (static_cast<int>(targets.size()) != n_targets)
    r.fail("targets", "holds " + std::to_string(targets.size()) + " targets but n_targets is " +
                          std::to_string(n_targets));
  for (size_t i = 0; i < targets.size(); ++i) {
    JsonObjectReader t(targets[i], file, "targets[" + std::to_string(i) + "]");
    Target tg;
    tg.id = static_cast<int>(t.integer("id", 0, n_targets - 1));
    if (tg.id != static_cast<int>(i)) t.fail("id", "expected " + std::to_string(i) + " (targets are listed by id)");
    tg.center.lat_deg = t.number("lat_deg");
    if (std::abs(tg.center.lat_deg) > 90.0) t.fail("lat_deg", "outside [-90, 90]");
    tg.center.lon_deg = t.number("lon_deg");
    if (std::abs(tg.center.lon_deg) > 180.0) t.fail("lon_deg", "outside [-180, 180]");
    tg.window.start_s = t.number("window_start_s");
    tg.window.end_s = t.number("window_end_s");
    if (!(tg.window.end_s - tg.window.start_s >= s.targets.observation_duration_s))
      t.fail("window_end_s", "window shorter than the observation duration");
    t.finish();
    inst.targets.push_back(tg);
  }

  const Json& nodes = r.array("nodes");
  const int k_max = s.targets.candidates_per_window;
  std::vector<int> per_target(static_cast<size_t>(n_targets), 0);
  for (size_t i = 0; i < nodes.size(); ++i) {
    JsonObjectReader q(nodes[i], file, "nodes[" + std::to_string(i) + "]");
    Node n;
    n.target = static_cast<int>(q.integer("target", 0, n_targets - 1));
    n.n = static_cast<int>(q.integer("n", 0, k_max - 1));
    if (n.n != per_target[static_cast<size_t>(n.target)]++)
      q.fail("n", "expected candidates of a target numbered 0, 1, ... in order");
    if (i > 0 && n.target < inst.nodes.back().target) q.fail("target", "nodes must be grouped by target in id order");
    n.t_s = q.number("t_s");
    const Window& w = inst.targets[static_cast<size_t>(n.target)].window;
    if (n.t_s < w.start_s || n.t_s > w.end_s - s.targets.observation_duration_s)
      q.fail("t_s", "outside the target's window minus the observation duration (eq. 4b)");
    n.attitude.roll_deg = q.number("roll_deg");
    n.attitude.pitch_deg = q.number("pitch_deg");
    n.attitude.yaw_deg = q.number("yaw_deg");
    if (std::abs(n.attitude.roll_deg) > 180.0 || std::abs(n.attitude.pitch_deg) > 180.0 ||
        std::abs(n.attitude.yaw_deg) > 180.0)
      q.fail("roll_deg", "attitude angles must lie in [-180, 180]");
    n.off_nadir_deg = q.number("off_nadir_deg");
    if (n.off_nadir_deg < 0.0 || n.off_nadir_deg > 90.0) q.fail("off_nadir_deg", "outside [0, 90]");
    n.gsd_m = q.number("gsd_m");
    if (!(n.gsd_m > 0.0)) q.fail("gsd_m", "must be positive");
    n.cloud_fraction = q.number("cloud_fraction");
    if (n.cloud_fraction < 0.0 || n.cloud_fraction > 1.0) q.fail("cloud_fraction", "outside [0, 1]");
    n.cn2 = q.number("cn2");
    if (n.cn2 < 0.0) q.fail("cn2", "must not be negative");
    n.f = static_cast<int>(q.integer("f", 0, 1));
    n.profit = q.number("profit");
    if (n.profit < 0.0 || n.profit > 1.0) q.fail("profit", "outside [0, 1]");
    q.finish();
    inst.nodes.push_back(n);
  }
  // Every target has exactly K candidates, as generation makes them (the schedulers rely on it).
  for (size_t t = 0; t < per_target.size(); ++t)
    if (per_target[t] != k_max)
      r.fail("nodes", "target " + std::to_string(t) + " has " + std::to_string(per_target[t]) +
                          " candidate nodes, expected " + std::to_string(k_max) +
                          " (scenario.targets.candidates_per_window)");
  r.finish();
  return inst;
}

Instance load_instance_file(const std::string& path) {
  return instance_from_json(parse_json_text(read_text_file(path), path), path);
}

}  // namespace aeos
