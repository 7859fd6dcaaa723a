#include "render/eval_charts.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "render/charts.hpp"

namespace aeos::render {

std::vector<std::string> write_eval_charts(const std::string& dir, const std::vector<EvalRow>& rows,
                                           const EvalConfig& config, GlProvider gl) {
  struct Acc {
    double n = 0, sum = 0, sum2 = 0;
    void add(double v) { n += 1, sum += v, sum2 += v * v; }
    double mean() const { return n > 0 ? sum / n : NAN; }
    double ci95() const {
      if (n < 2) return 0.0;
      const double var = (sum2 - sum * sum / n) / (n - 1);
      return 1.96 * std::sqrt(std::max(0.0, var) / n);
    }
  };
  std::map<std::tuple<int, int, std::string>, std::pair<Acc, Acc>> acc;  // (case, N, algo) -> profit, precision
  std::set<int> cases, sizes;
  for (const EvalRow& r : rows) {
    auto& a = acc[{r.task.case_id, r.task.n, r.algo}];
    a.first.add(r.metrics.profit);
    a.second.add(100.0 * r.metrics.precision);
    cases.insert(r.task.case_id);
    sizes.insert(r.task.n);
  }
  std::vector<std::string> written;
  for (int c : cases) {
    GroupedBarChart profit, prec;
    profit.title = "Case " + std::to_string(c) + ": mean profit per algorithm and N (95 % intervals)";
    prec.title = "Case " + std::to_string(c) + ": mean precision per algorithm and N (95 % intervals)";
    profit.y_label = "profit (eq. 4a)";
    prec.y_label = "precision, %";
    profit.x_label = prec.x_label = "number of targets N";
    prec.y_max = 100.0;
    for (int n : sizes) {
      profit.groups.push_back("N = " + std::to_string(n));
      prec.groups.push_back("N = " + std::to_string(n));
    }
    for (const std::string& algo : config.algos) {
      std::vector<double> pv, pe, qv, qe;
      for (int n : sizes) {
        const auto it = acc.find({c, n, algo});
        const bool ok = it != acc.end();
        pv.push_back(ok ? it->second.first.mean() : NAN);
        pe.push_back(ok ? it->second.first.ci95() : 0.0);
        qv.push_back(ok ? it->second.second.mean() : NAN);
        qe.push_back(ok ? it->second.second.ci95() : 0.0);
      }
      profit.series.push_back(algo), prec.series.push_back(algo);
      profit.values.push_back(pv), profit.errors.push_back(pe);
      prec.values.push_back(qv), prec.errors.push_back(qe);
    }
    const std::string a = (std::filesystem::path(dir) / ("profit-case" + std::to_string(c) + ".png")).string();
    const std::string b = (std::filesystem::path(dir) / ("precision-case" + std::to_string(c) + ".png")).string();
    write_chart_png(a, profit, 1280, 720, gl);
    write_chart_png(b, prec, 1280, 720, gl);
    written.push_back(a);
    written.push_back(b);
  }
  return written;
}

}  // namespace aeos::render
