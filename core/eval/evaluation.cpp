#include "core/eval/evaluation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/io/number_text.hpp"
#include "core/schedule/schedulers.hpp"
#include "core/scenario/scenario_json.hpp"

namespace aeos {

bool EvalRow::operator==(const EvalRow& o) const {
  const ScheduleMetrics &a = metrics, &b = o.metrics;
  return task == o.task && seed == o.seed && algo == o.algo && a.profit == b.profit &&
         a.n_scheduled == b.n_scheduled && a.n_useful == b.n_useful && a.manoeuvre_s == b.manoeuvre_s &&
         a.wasted_manoeuvre_s == b.wasted_manoeuvre_s && a.optimum == b.optimum && upper_bound == o.upper_bound;
}

std::optional<std::string> find_error_in_eval_config(const EvalConfig& c) {
  if (c.cases.empty()) return "--cases: give at least one case";
  for (int k : c.cases)
    if (k < 1 || k > 4) return "--cases: " + std::to_string(k) + " is not one of the paper's cases 1..4";
  if (c.sizes.empty()) return "--sizes: give at least one size";
  for (int n : c.sizes)
    if (n < 1 || n > 5000) return "--sizes: " + std::to_string(n) + " is outside [1, 5000]";
  if (c.instances < 1 || c.instances >= (1 << 20)) return "--instances: must be in [1, 1048575]";
  if (c.algos.empty()) return "--algos: give at least one algorithm";
  for (const std::string& a : c.algos) {
    const auto& known = scheduler_names();
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      return "--algos: unknown algorithm '" + a + "' (known: " + list + ")";
    }
  }
  if (!(c.time_limit_s > 0.0)) return "--time-limit: must be positive";
  // Infinity would be written to config.json as null, and the run could then never be resumed.
  if (!std::isfinite(c.time_limit_s)) return "--time-limit: must be a finite number of seconds";
  if (!(c.slew_power_w > 0.0)) return "--slew-power: must be positive";
  if (!std::isfinite(c.slew_power_w)) return "--slew-power: must be a finite number of watts";
  return std::nullopt;
}

uint64_t evaluation_seed(int case_id, int n, int index) {
  return (uint64_t{1} << 62) + (static_cast<uint64_t>(case_id) << 40) + (static_cast<uint64_t>(n) << 20) +
         static_cast<uint64_t>(index);
}

std::vector<EvalTask> evaluation_tasks(const EvalConfig& c) {
  std::vector<EvalTask> out;
  for (int k : c.cases)
    for (int n : c.sizes)
      for (int i = 0; i < c.instances; ++i) out.push_back({k, n, i});
  return out;
}

std::vector<EvalTask> shard_tasks(const std::vector<EvalTask>& all, int k, int m) {
  std::vector<EvalTask> out;
  for (size_t i = static_cast<size_t>(k - 1); i < all.size(); i += static_cast<size_t>(m)) out.push_back(all[i]);
  return out;
}

std::vector<EvalRow> evaluate_task(const EvalTask& task, const EvalConfig& c) {
  const uint64_t seed = evaluation_seed(task.case_id, task.n, task.index);
  const Instance inst = generate_instance(case_scenario(task.case_id), task.n, seed);
  const SchedulingGraph graph(inst);
  SchedulerOptions so;
  so.time_limit_s = c.time_limit_s;
  so.model_path = c.model_path;
  const Schedule exact = schedule_exact(graph, so);
  std::optional<double> optimum;
  if (exact.report.proven_optimal) optimum = exact.total_profit();
  std::vector<EvalRow> rows;
  for (const std::string& algo : c.algos) {
    const Schedule s = algo == "exact" ? exact : run_scheduler(algo, graph, so);
    EvalRow r;
    r.task = task;
    r.seed = seed;
    r.algo = algo;
    r.metrics = compute_metrics(s, MetricsConfig{c.slew_power_w}, optimum);
    r.upper_bound = exact.report.upper_bound.value_or(exact.total_profit());
    r.time_s = s.report.wall_s;
    rows.push_back(r);
  }
  return rows;
}

std::string eval_csv_header() {
  return "case,n,index,seed,algo,profit,n_scheduled,n_useful,precision,discarded,discarded_pct,manoeuvre_s,"
         "wasted_manoeuvre_s,wasted_energy_j,optimum,profit_pct_of_optimum,upper_bound,time_s\n";
}

std::string eval_row_to_csv(const EvalRow& r) {
  const ScheduleMetrics& m = r.metrics;
  return std::to_string(r.task.case_id) + "," + std::to_string(r.task.n) + "," + std::to_string(r.task.index) + "," +
         std::to_string(r.seed) + "," + r.algo + "," + shortest_text(m.profit) + "," + std::to_string(m.n_scheduled) + "," +
         std::to_string(m.n_useful) + "," + shortest_text(m.precision) + "," + std::to_string(m.discarded) + "," +
         shortest_text(m.discarded_pct) + "," + shortest_text(m.manoeuvre_s) + "," + shortest_text(m.wasted_manoeuvre_s) + "," +
         shortest_text(m.wasted_energy_j) + "," + (m.optimum ? shortest_text(*m.optimum) : "") + "," +
         (m.profit_pct_of_optimum ? shortest_text(*m.profit_pct_of_optimum) : "") + "," + shortest_text(r.upper_bound) + "," +
         shortest_text(r.time_s) + "\n";
}

EvalRow eval_row_from_csv(const std::string& line, const std::string& file, int line_no) {
  std::vector<std::string> f;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.push_back("");
  auto fail = [&](const std::string& what) -> EvalRow {
    throw InputError(file + ": line " + std::to_string(line_no) + ": " + what);
  };
  if (f.size() != 18) return fail("expected 18 fields, got " + std::to_string(f.size()));
  auto to_d = [&](const std::string& s, const char* name) {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
      fail(std::string("field '") + name + "': '" + s + "' is not a number");
    return v;
  };
  auto to_i = [&](const std::string& s, const char* name) {
    long long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(std::string("field '") + name + "': '" + s + "' is not an integer");
    return v;
  };
  EvalRow r;
  r.task = {static_cast<int>(to_i(f[0], "case")), static_cast<int>(to_i(f[1], "n")),
            static_cast<int>(to_i(f[2], "index"))};
  {
    uint64_t s = 0;
    const auto res = std::from_chars(f[3].data(), f[3].data() + f[3].size(), s);
    if (res.ec != std::errc() || res.ptr != f[3].data() + f[3].size()) fail("field 'seed': not an integer");
    r.seed = s;
  }
  if (r.seed != evaluation_seed(r.task.case_id, r.task.n, r.task.index))
    fail("field 'seed' does not match case, n and index");
  r.algo = f[4];
  ScheduleMetrics& m = r.metrics;
  m.profit = to_d(f[5], "profit");
  m.n_scheduled = static_cast<int>(to_i(f[6], "n_scheduled"));
  m.n_useful = static_cast<int>(to_i(f[7], "n_useful"));
  m.precision = to_d(f[8], "precision");
  m.discarded = static_cast<int>(to_i(f[9], "discarded"));
  m.discarded_pct = to_d(f[10], "discarded_pct");
  m.manoeuvre_s = to_d(f[11], "manoeuvre_s");
  m.wasted_manoeuvre_s = to_d(f[12], "wasted_manoeuvre_s");
  m.wasted_energy_j = to_d(f[13], "wasted_energy_j");
  if (!f[14].empty()) m.optimum = to_d(f[14], "optimum");
  if (!f[15].empty()) m.profit_pct_of_optimum = to_d(f[15], "profit_pct_of_optimum");
  r.upper_bound = to_d(f[16], "upper_bound");
  r.time_s = to_d(f[17], "time_s");
  return r;
}

std::vector<EvalRow> read_eval_csv(const std::string& path, bool* dropped_partial) {
  const std::string text = read_text_file(path);
  if (dropped_partial) *dropped_partial = false;
  std::vector<EvalRow> rows;
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    ++line_no;
    if (nl == std::string::npos) {  // cut short by a kill: the instance will be run again
      if (dropped_partial) *dropped_partial = true;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (line_no == 1) {
      if (line + "\n" != eval_csv_header()) throw InputError(path + ": line 1: not an aeos evaluation header");
      continue;
    }
    rows.push_back(eval_row_from_csv(line, path, line_no));
  }
  if (line_no == 0) throw InputError(path + ": empty file (expected the aeos evaluation header)");
  return rows;
}

}  // namespace aeos
