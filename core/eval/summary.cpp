// The Markdown summary of an evaluation run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "core/eval/evaluation.hpp"

namespace aeos {

namespace {

struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double mean() const {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
  // Half-width of the normal 95 % interval of the mean.
  double ci95() const {
    if (v.size() < 2) return 0.0;
    const double m = mean();
    double ss = 0.0;
    for (double x : v) ss += (x - m) * (x - m);
    return 1.96 * std::sqrt(ss / static_cast<double>(v.size() - 1)) / std::sqrt(static_cast<double>(v.size()));
  }
  double quantile(double q) const {
    if (v.empty()) return 0.0;
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s[static_cast<size_t>(std::round(q * static_cast<double>(s.size() - 1)))];
  }
};

struct Group {
  Stat profit, precision, n_sch, discarded, discarded_pct, wasted_j, pct_opt, time_s, optimum;
  int proven = 0;
};

std::string fmt(const char* f, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// One value and a unit suffix (may be empty).
std::string fmt(const char* f, double a, const char* suffix = "") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a, suffix);
  return buf;
}

std::string pm(const Stat& s, const char* f = "%.2f ± %.2f") { return fmt(f, s.mean(), s.ci95()); }

std::string pct_change(double now, double base) {
  if (base <= 0.0) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * (now - base) / base);
  return buf;
}

}  // namespace

std::string eval_summary_markdown(const std::vector<EvalRow>& rows, const EvalConfig& c, double wall_s) {
  // (case, n, algo) and (case, algo) groups; algorithms in the order of the config.
  std::map<std::tuple<int, int, std::string>, Group> by_size;
  std::map<std::pair<int, std::string>, Group> by_case;
  for (const EvalRow& r : rows) {
    for (Group* g : {&by_size[{r.task.case_id, r.task.n, r.algo}], &by_case[{r.task.case_id, r.algo}]}) {
      const ScheduleMetrics& m = r.metrics;
      g->profit.add(m.profit);
      g->precision.add(100.0 * m.precision);
      g->n_sch.add(m.n_scheduled);
      g->discarded.add(m.discarded);
      g->discarded_pct.add(m.discarded_pct);
      g->wasted_j.add(m.wasted_energy_j / 1000.0);
      if (m.profit_pct_of_optimum) g->pct_opt.add(*m.profit_pct_of_optimum);
      if (m.optimum) g->optimum.add(*m.optimum), ++g->proven;
      g->time_s.add(r.time_s);
    }
  }

  std::string md = "# Evaluation summary\n\n";
  std::string cases, sizes;
  for (int k : c.cases) cases += (cases.empty() ? "" : ",") + std::to_string(k);
  for (int n : c.sizes) sizes += (sizes.empty() ? "" : ",") + std::to_string(n);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%zu rows; cases %s; sizes %s; %d instances each; slew power %.0f W; exact time limit %.0f s; "
                "wall time %.1f s.\nSeeds: 2^62 + case 2^40 + N 2^20 + index (disjoint from training seeds). "
                "Intervals are 95 %% normal intervals of the mean.\n\n",
                rows.size(), cases.c_str(), sizes.c_str(), c.instances, c.slew_power_w, c.time_limit_s, wall_s);
  md += buf;

  md += "## Per case, size and algorithm\n\n";
  md += "| case | N | algorithm | profit | % of optimum | precision % | N_sch | discarded % | wasted energy kJ | "
        "time ms (median / max) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (int k : c.cases)
    for (int n : c.sizes)
      for (const std::string& a : c.algos) {
        const auto it = by_size.find({k, n, a});
        if (it == by_size.end()) continue;
        const Group& g = it->second;
        md += "| " + std::to_string(k) + " | " + std::to_string(n) + " | " + a + " | " + pm(g.profit) + " | " +
              (g.pct_opt.v.empty() ? "n/a" : pm(g.pct_opt, "%.1f ± %.1f")) + " | " + pm(g.precision, "%.1f ± %.1f") +
              " | " + pm(g.n_sch, "%.1f ± %.1f") + " | " + pm(g.discarded_pct, "%.1f ± %.1f") + " | " +
              pm(g.wasted_j, "%.1f ± %.1f") + " | " +
              fmt("%.2f / %.2f", 1000.0 * g.time_s.quantile(0.5), 1000.0 * g.time_s.quantile(1.0)) + " |\n";
      }

  const std::vector<std::string> baselines = {"max-resolution", "max-targets"};
  md += "\n## Against the baselines (all sizes of a case pooled, as the paper quotes them)\n\n";
  md += "Reduction = change of the mean against the baseline's mean: negative is fewer discarded images or less "
        "energy wasted.\n\n";
  md += "| case | algorithm | baseline | discarded images | energy waste | profit | precision (points) |\n"
        "|---|---|---|---|---|---|---|\n";
  for (int k : c.cases)
    for (const std::string& a : c.algos)
      for (const std::string& b : baselines) {
        if (std::find(baselines.begin(), baselines.end(), a) != baselines.end()) continue;
        const auto ia = by_case.find({k, a}), ib = by_case.find({k, b});
        if (ia == by_case.end() || ib == by_case.end()) continue;
        const Group &ga = ia->second, &gb = ib->second;
        md += "| " + std::to_string(k) + " | " + a + " | " + b + " | " +
              pct_change(ga.discarded.mean(), gb.discarded.mean()) + " | " +
              pct_change(ga.wasted_j.mean(), gb.wasted_j.mean()) + " | " +
              pct_change(ga.profit.mean(), gb.profit.mean()) + " | " +
              fmt("%+.1f%s", ga.precision.mean() - gb.precision.mean()) + " |\n";
      }

  md += "\n## The optimum\n\n| case | N | proven optimal | mean optimum | exact time ms (median / max) |\n"
        "|---|---|---|---|---|\n";
  for (int k : c.cases)
    for (int n : c.sizes) {
      const auto it = by_size.find({k, n, c.algos.front()});
      if (it == by_size.end()) continue;
      const Group& g = it->second;
      const auto ie = by_size.find({k, n, std::string("exact")});
      md += "| " + std::to_string(k) + " | " + std::to_string(n) + " | " + std::to_string(g.proven) + " / " +
            std::to_string(g.profit.v.size()) + " | " + pm(g.optimum) + " | " +
            (ie == by_size.end()
                 ? std::string("not run")
                 : fmt("%.2f / %.2f", 1000.0 * ie->second.time_s.quantile(0.5), 1000.0 * ie->second.time_s.quantile(1.0))) +
            " |\n";
    }
  return md;
}

}  // namespace aeos
