#include "core/scenario/scenario_json.hpp"

#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/scenario/embedded_scenarios.hpp"

namespace aeos {

Json scenario_to_json(const Scenario& s) {
  Json j;
  j["format"] = kScenarioFormat;
  j["name"] = s.name;
  j["orbit"] = {{"altitude_km", s.orbit.altitude_km},
                {"inclination_deg", s.orbit.inclination_deg},
                {"raan_deg", s.orbit.raan_deg},
                {"arg_latitude0_deg", s.orbit.arg_latitude0_deg}};
  j["observation_period_s"] = s.observation_period_s;
  j["targets"] = {{"side_km", s.targets.side_km},
                  {"observation_duration_s", s.targets.observation_duration_s},
                  {"candidates_per_window", s.targets.candidates_per_window},
                  {"window_min_s", s.targets.window_min_s}};
  j["agility"] = {{"roll_max_deg", s.agility.roll_max_deg},
                  {"pitch_max_deg", s.agility.pitch_max_deg},
                  {"yaw_max_deg", s.agility.yaw_max_deg},
                  {"off_nadir_max_deg", s.agility.off_nadir_max_deg}};
  j["imaging"] = {{"gsd_nadir_m", s.imaging.gsd_nadir_m}, {"delta_max", s.imaging.delta_max}};
  j["clouds"] = {{"altitude_km", s.clouds.altitude_km},
                 {"cell_km", s.clouds.cell_km},
                 {"p_clouds", s.clouds.p_clouds},
                 {"cluster_km", s.clouds.cluster_km}};
  j["turbulence"] = {{"altitude_km", s.turbulence.altitude_km},
                     {"cell_km", s.turbulence.cell_km},
                     {"p_cn2", s.turbulence.p_cn2},
                     {"cn2_max", s.turbulence.cn2_max}};
  return j;
}

Scenario scenario_from_json(const Json& j, const std::string& file, const std::string& path) {
  JsonObjectReader r(j, file, path);
  const std::string format = r.string("format");
  if (format != kScenarioFormat)
    r.fail("format", "'" + format + "' is not a format this build reads (expected '" + kScenarioFormat + "')");
  Scenario s;
  s.name = r.string("name");
  {
    JsonObjectReader o = r.object("orbit");
    s.orbit.altitude_km = o.number("altitude_km");
    s.orbit.inclination_deg = o.number("inclination_deg");
    s.orbit.raan_deg = o.number("raan_deg");
    s.orbit.arg_latitude0_deg = o.number("arg_latitude0_deg");
    o.finish();
  }
  s.observation_period_s = r.number("observation_period_s");
  {
    JsonObjectReader o = r.object("targets");
    s.targets.side_km = o.number("side_km");
    s.targets.observation_duration_s = o.number("observation_duration_s");
    s.targets.candidates_per_window = static_cast<int>(o.integer("candidates_per_window", 1, 64));
    s.targets.window_min_s = o.number("window_min_s");
    o.finish();
  }
  {
    JsonObjectReader o = r.object("agility");
    s.agility.roll_max_deg = o.number("roll_max_deg");
    s.agility.pitch_max_deg = o.number("pitch_max_deg");
    s.agility.yaw_max_deg = o.number("yaw_max_deg");
    s.agility.off_nadir_max_deg = o.number("off_nadir_max_deg");
    o.finish();
  }
  {
    JsonObjectReader o = r.object("imaging");
    s.imaging.gsd_nadir_m = o.number("gsd_nadir_m");
    s.imaging.delta_max = o.number("delta_max");
    o.finish();
  }
  {
    JsonObjectReader o = r.object("clouds");
    s.clouds.altitude_km = o.number("altitude_km");
    s.clouds.cell_km = o.number("cell_km");
    s.clouds.p_clouds = o.number("p_clouds");
    s.clouds.cluster_km = o.number("cluster_km");
    o.finish();
  }
  {
    JsonObjectReader o = r.object("turbulence");
    s.turbulence.altitude_km = o.number("altitude_km");
    s.turbulence.cell_km = o.number("cell_km");
    s.turbulence.p_cn2 = o.number("p_cn2");
    s.turbulence.cn2_max = o.number("cn2_max");
    o.finish();
  }
  r.finish();
  if (auto err = find_error_in_scenario(s)) {
    // The checker names keys from the scenario's root; prefix the object's own path.
    const std::string prefix = path.empty() ? "" : path + ".";
    std::string msg = *err;
    if (msg.rfind("key '", 0) == 0) msg.insert(5, prefix);
    throw InputError(file + ": " + msg);
  }
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  return scenario_from_json(parse_json_text(read_text_file(path), path), path);
}

Scenario default_scenario() {
  const std::string text(embedded_default_scenario_json());
  return scenario_from_json(parse_json_text(text, "<embedded default scenario>"), "<embedded default scenario>");
}

}  // namespace aeos

namespace aeos {

Scenario case_scenario(int case_id) {
  const std::string text(embedded_case_scenario_json(case_id));
  if (text.empty()) throw InputError("case " + std::to_string(case_id) + " does not exist (the paper's cases are 1..4)");
  const std::string name = "<embedded scenario case" + std::to_string(case_id) + ">";
  return scenario_from_json(parse_json_text(text, name), name);
}

}  // namespace aeos
