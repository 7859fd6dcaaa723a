#include "core/schedule/schedule_json.hpp"

#include <charconv>
#include <cstdio>

#include "core/io/files.hpp"
#include "core/io/number_text.hpp"
#include "core/scenario/instance_json.hpp"

namespace aeos {

std::string instance_fingerprint(const Instance& instance) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : instance_to_text(instance)) h = (h ^ c) * 0x100000001b3ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Json schedule_to_json(const Instance& instance, const Schedule& s, const ScheduleMetrics& m) {
  Json j;
  j["format"] = kScheduleFormat;
  j["algorithm"] = s.algorithm;
  j["instance"] = {{"scenario", instance.scenario.name},
                   {"n_targets", instance.n_targets()},
                   {"seed", instance.seed},
                   {"fingerprint", instance_fingerprint(instance)}};
  Json obs = Json::array();
  for (const Observation& o : s.observations) {
    Json j_obs = node_to_json(o.node);
    j_obs["node"] = o.node_index >= 0 ? Json(o.node_index) : Json(nullptr);
    j_obs["transition_s"] = o.transition_s;
    obs.push_back(std::move(j_obs));
  }
  j["observations"] = std::move(obs);
  Json metrics = {{"profit", m.profit},
                  {"n_scheduled", m.n_scheduled},
                  {"n_useful", m.n_useful},
                  {"precision", m.precision},
                  {"discarded", m.discarded},
                  {"discarded_pct", m.discarded_pct},
                  {"manoeuvre_s", m.manoeuvre_s},
                  {"wasted_manoeuvre_s", m.wasted_manoeuvre_s},
                  {"wasted_energy_j", m.wasted_energy_j}};
  metrics["optimum"] = m.optimum ? Json(*m.optimum) : Json(nullptr);
  metrics["profit_pct_of_optimum"] = m.profit_pct_of_optimum ? Json(*m.profit_pct_of_optimum) : Json(nullptr);
  j["metrics"] = std::move(metrics);
  j["solver"] = {{"wall_s", s.report.wall_s},
                 {"proven_optimal", s.report.proven_optimal},
                 {"upper_bound", s.report.upper_bound ? Json(*s.report.upper_bound) : Json(nullptr)},
                 {"labels", s.report.labels}};
  return j;
}

std::string schedule_to_csv(const Schedule& s) {
  std::string out =
      "index,target,node,t_s,roll_deg,pitch_deg,yaw_deg,transition_s,off_nadir_deg,gsd_m,cloud_fraction,cn2,f,"
      "profit\n";
  for (size_t k = 0; k < s.observations.size(); ++k) {
    const Observation& o = s.observations[k];
    const Node& n = o.node;
    out += std::to_string(k) + "," + std::to_string(n.target) + "," +
           (o.node_index >= 0 ? std::to_string(o.node_index) : std::string()) + "," + shortest_text(n.t_s) + "," +
           shortest_text(n.attitude.roll_deg) + "," + shortest_text(n.attitude.pitch_deg) + "," + shortest_text(n.attitude.yaw_deg) + "," +
           shortest_text(o.transition_s) + "," + shortest_text(n.off_nadir_deg) + "," + shortest_text(n.gsd_m) + "," + shortest_text(n.cloud_fraction) +
           "," + shortest_text(n.cn2) + "," + std::to_string(n.f) + "," + shortest_text(n.profit) + "\n";
  }
  return out;
}

Schedule schedule_from_json(const Json& j, const std::string& file, const Instance& instance) {
  JsonObjectReader r(j, file, "");
  const std::string format = r.string("format");
  if (format != kScheduleFormat)
    r.fail("format", "'" + format + "' is not a format this build reads (expected '" + kScheduleFormat + "')");
  Schedule s;
  s.algorithm = r.string("algorithm");
  {
    JsonObjectReader i = r.object("instance");
    i.string("scenario");
    i.integer("n_targets", 1, kMaxTargets);
    i.unsigned_integer("seed");
    const std::string fp = i.string("fingerprint");
    if (fp != instance_fingerprint(instance))
      i.fail("fingerprint", "this schedule belongs to another instance (fingerprint " + fp + ", the instance's is " +
                                instance_fingerprint(instance) + ")");
    i.finish();
  }
  const Json& obs = r.array("observations");
  for (size_t k = 0; k < obs.size(); ++k) {
    JsonObjectReader o(obs[k], file, "observations[" + std::to_string(k) + "]");
    Observation ob;
    Node& n = ob.node;
    n.target = static_cast<int>(o.integer("target", 0, instance.n_targets() - 1));
    const Json& node = o.any("node");
    if (node.is_null()) {
      ob.node_index = -1;
    } else if (node.is_number_integer() && node.get<long long>() >= 0 &&
               node.get<long long>() < static_cast<long long>(instance.nodes.size())) {
      ob.node_index = node.get<int>();
    } else {
      o.fail("node", "expected null or a node index of the instance");
    }
    n.n = static_cast<int>(o.integer("n", -1, 64));
    n.t_s = o.number("t_s");
    n.attitude = {o.number("roll_deg"), o.number("pitch_deg"), o.number("yaw_deg")};
    ob.transition_s = o.number("transition_s");
    n.off_nadir_deg = o.number("off_nadir_deg");
    n.gsd_m = o.number("gsd_m");
    n.cloud_fraction = o.number("cloud_fraction");
    n.cn2 = o.number("cn2");
    n.f = static_cast<int>(o.integer("f", 0, 1));
    n.profit = o.number("profit");
    o.finish();
    s.observations.push_back(ob);
  }
  r.any("metrics");  // derived; recomputed by whoever needs them
  {
    JsonObjectReader v = r.object("solver");
    s.report.wall_s = v.number("wall_s");
    const Json& opt = v.any("proven_optimal");
    if (!opt.is_boolean()) v.fail("proven_optimal", "expected a boolean, got " + json_type_name(opt));
    s.report.proven_optimal = opt.get<bool>();
    const Json& ub = v.any("upper_bound");
    if (!ub.is_null()) {
      if (!ub.is_number()) v.fail("upper_bound", "expected null or a number");
      s.report.upper_bound = ub.get<double>();
    }
    s.report.labels = v.integer("labels", 0, INT64_MAX);
    v.finish();
  }
  r.finish();
  return s;
}

Schedule load_schedule_file(const std::string& path, const Instance& instance) {
  return schedule_from_json(parse_json_text(read_text_file(path), path), path, instance);
}

}  // namespace aeos
