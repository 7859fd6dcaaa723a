// aeos evaluate: the paper's evaluation grid on both cores, journaled so it can be interrupted and
// resumed without losing or double-counting an instance, split into shards for a cluster's job
// array, and merged.
#include <fcntl.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "app/cli/commands.hpp"
#include "app/cli/progress.hpp"
#include "core/eval/evaluation.hpp"
#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/scenario/json_reader.hpp"
#include "render/eval_charts.hpp"

namespace aeos::cli {

namespace {

namespace fs = std::filesystem;

Json config_to_json(const EvalConfig& c) {
  return {{"format", "aeos-evaluation/1"}, {"cases", c.cases},           {"sizes", c.sizes},
          {"instances", c.instances},       {"algos", c.algos},           {"time_limit_s", c.time_limit_s},
          {"slew_power_w", c.slew_power_w}, {"model", c.model_path}};
}

// A results folder belongs to one configuration: resuming or merging with another is refused.
void check_or_write_config(const fs::path& dir, const EvalConfig& c) {
  const fs::path p = dir / "config.json";
  const Json want = config_to_json(c);
  if (fs::exists(p)) {
    const Json have = parse_json_text(read_text_file(p.string()), p.string());
    if (have != want)
      throw InputError(p.string() + ": this folder holds an evaluation with another configuration (" + have.dump() +
                       "); use a new folder or the same options");
    return;
  }
  write_file_atomic(p.string(), want.dump(2) + "\n");
}

EvalConfig read_config(const fs::path& dir) {
  const fs::path p = dir / "config.json";
  const std::string file = p.string();
  const Json j = parse_json_text(read_text_file(file), file);
  JsonObjectReader r(j, file, "");
  if (r.string("format") != "aeos-evaluation/1") r.fail("format", "expected 'aeos-evaluation/1'");
  EvalConfig c;
  auto ints = [&](const char* key) {
    std::vector<int> v;
    for (const Json& x : r.array(key)) {
      if (!x.is_number_integer()) r.fail(key, "expected integers");
      v.push_back(x.get<int>());
    }
    return v;
  };
  c.cases = ints("cases");
  c.sizes = ints("sizes");
  c.instances = static_cast<int>(r.integer("instances", 1, (1 << 20) - 1));
  c.algos.clear();
  for (const Json& x : r.array("algos")) {
    if (!x.is_string()) r.fail("algos", "expected strings");
    c.algos.push_back(x.get<std::string>());
  }
  c.time_limit_s = r.number("time_limit_s");
  c.slew_power_w = r.number("slew_power_w");
  c.model_path = r.string("model");
  r.finish();
  if (auto e = find_error_in_eval_config(c)) throw InputError(file + ": " + *e);
  return c;
}

using TaskKey = std::tuple<int, int, int>;
TaskKey key_of(const EvalTask& t) { return {t.case_id, t.n, t.index}; }

// Rows of the tasks whose every algorithm is present; the others are dropped (run again).
std::vector<EvalRow> complete_rows(const std::vector<EvalRow>& rows, const EvalConfig& c,
                                   std::set<TaskKey>* done) {
  // Only this configuration's tasks and algorithms count: a row of any other (a hand-edited or
  // copied journal) is dropped like an unfinished one, so it can neither fill a gap nor be summarised.
  std::set<TaskKey> valid;
  for (const EvalTask& t : evaluation_tasks(c)) valid.insert(key_of(t));
  std::map<TaskKey, std::vector<const EvalRow*>> by_task;
  for (const EvalRow& r : rows)
    if (valid.count(key_of(r.task)) && std::find(c.algos.begin(), c.algos.end(), r.algo) != c.algos.end())
      by_task[key_of(r.task)].push_back(&r);
  std::vector<EvalRow> out;
  for (const auto& [key, rs] : by_task) {
    std::set<std::string> algos;
    for (const EvalRow* r : rs) algos.insert(r->algo);
    if (rs.size() != c.algos.size() || algos.size() != c.algos.size()) continue;
    done->insert(key);
    for (const EvalRow* r : rs) out.push_back(*r);
  }
  return out;
}

std::string rows_text(const std::vector<EvalRow>& rows) {
  std::string s = eval_csv_header();
  for (const EvalRow& r : rows) s += eval_row_to_csv(r);
  return s;
}

// The figures beside summary.md (render/eval_charts.hpp). The results are already safe on disk, so a
// failure here is reported and the command still succeeds.
void write_charts(const fs::path& dir, const std::vector<EvalRow>& all, const EvalConfig& c) {
  try {
    const auto files = render::write_eval_charts(dir.string(), all, c);
    if (!files.empty()) std::printf("wrote %zu charts (%s, ...)\n", files.size(), files.front().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aeos: warning: charts not written: %s\n", e.what());
  }
}

int run_grid(const EvalConfig& c, const fs::path& dir, int shard_k, int shard_m, int threads) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw OutputError(dir.string() + ": cannot create the output folder (" + ec.message() + ")");
  check_or_write_config(dir, c);
  const bool sharded = shard_m > 0;
  const fs::path results =
      dir / (sharded ? "results-" + std::to_string(shard_k) + "-of-" + std::to_string(shard_m) + ".csv" : "results.csv");

  std::vector<EvalTask> tasks = evaluation_tasks(c);
  if (sharded) tasks = shard_tasks(tasks, shard_k, shard_m);

  std::set<TaskKey> done;
  std::vector<EvalRow> kept;
  if (fs::exists(results)) {
    bool partial = false;
    const std::vector<EvalRow> rows = read_eval_csv(results.string(), &partial);
    kept = complete_rows(rows, c, &done);
    if (partial || kept.size() != rows.size()) write_file_atomic(results.string(), rows_text(kept));
    std::fprintf(stderr, "resuming %s: %zu instances already done%s\n", results.string().c_str(), done.size(),
                 partial || kept.size() != rows.size() ? " (an unfinished one will run again)" : "");
  } else {
    write_file_atomic(results.string(), eval_csv_header());
  }
  std::vector<EvalTask> pending;
  for (const EvalTask& t : tasks)
    if (!done.count(key_of(t))) pending.push_back(t);

  const int fd = ::open(results.c_str(), O_WRONLY | O_APPEND);
  if (fd < 0) throw OutputError(results.string() + ": cannot append");
  const auto t0 = std::chrono::steady_clock::now();
  ProgressBar bar(static_cast<long>(pending.size()), "instances");
  std::string error;
  std::atomic<bool> failed{false};
  omp_set_num_threads(threads);
  std::fprintf(stderr, "evaluating %zu instances on %d threads -> %s\n", pending.size(), threads, results.c_str());
#pragma omp parallel for schedule(dynamic, 1)
  for (size_t i = 0; i < pending.size(); ++i) {
    if (failed.load()) continue;  // an error stops the run; finished instances stay journaled
    std::string text;
    try {
      for (const EvalRow& r : evaluate_task(pending[i], c)) text += eval_row_to_csv(r);
    } catch (const std::exception& e) {
#pragma omp critical(aeos_eval_write)
      if (error.empty()) error = e.what();
      failed = true;
      continue;
    }
#pragma omp critical(aeos_eval_write)
    {
      // One write per instance: all its rows land together or (killed mid-way) as a cut last
      // line, which the next run drops and redoes.
      if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()) || ::fsync(fd) != 0) {
        if (error.empty()) error = results.string() + ": write failed";
        failed = true;
      }
      bar.advance();
    }
  }
  ::close(fd);
  if (!error.empty()) throw OutputError(error);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!sharded) {
    const std::vector<EvalRow> all = read_eval_csv(results.string());
    write_file_atomic((dir / "summary.md").string(), eval_summary_markdown(all, c, wall));
    std::printf("wrote %s and %s (%.1f s)\n", results.c_str(), (dir / "summary.md").c_str(), wall);
    write_charts(dir, all, c);
  } else {
    std::printf("wrote %s (%.1f s); run `aeos evaluate --merge -o %s` once every shard is done\n", results.c_str(),
                wall, dir.c_str());
  }
  return 0;
}

int merge(const fs::path& dir) {
  const EvalConfig c = read_config(dir);
  std::map<std::pair<TaskKey, std::string>, EvalRow> rows;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("results-", 0) != 0 || e.path().extension() != ".csv") continue;
    ++files;
    for (const EvalRow& r : read_eval_csv(e.path().string())) {
      const auto key = std::make_pair(key_of(r.task), r.algo);
      const auto [it, fresh] = rows.emplace(key, r);
      if (!fresh && !(it->second == r))
        throw InputError(e.path().string() + ": case " + std::to_string(r.task.case_id) + ", N " +
                         std::to_string(r.task.n) + ", instance " + std::to_string(r.task.index) + ", " + r.algo +
                         " differs from the same row in another shard");
    }
  }
  if (files == 0) throw InputError(dir.string() + ": no results-K-of-M.csv shard files to merge");
  std::vector<EvalRow> all;
  for (auto& [k, r] : rows) all.push_back(r);
  std::set<TaskKey> done;
  all = complete_rows(all, c, &done);
  const size_t expected = evaluation_tasks(c).size();
  if (done.size() != expected)
    throw InputError(dir.string() + ": " + std::to_string(expected - done.size()) + " of " + std::to_string(expected) +
                     " instances are missing from the shards; run the unfinished shards again (they resume)");
  std::sort(all.begin(), all.end(), [&](const EvalRow& a, const EvalRow& b) {
    if (key_of(a.task) != key_of(b.task)) return key_of(a.task) < key_of(b.task);
    return std::find(c.algos.begin(), c.algos.end(), a.algo) < std::find(c.algos.begin(), c.algos.end(), b.algo);
  });
  write_file_atomic((dir / "results.csv").string(), rows_text(all));
  write_file_atomic((dir / "summary.md").string(), eval_summary_markdown(all, c, 0.0));
  write_charts(dir, all, c);
  std::printf("merged %d shard files, %zu instances -> %s, %s\n", files, done.size(), (dir / "results.csv").c_str(),
              (dir / "summary.md").c_str());
  return 0;
}

// The paper's Fig. 4: finished evaluations of several models (`--algos dqn,...`, one --model each)
// side by side. Each folder's dqn rows become a series named after the folder; the other algorithms
// (exact, for the optimum) come from the first folder. The grids must be the same instances.
int compare(const std::vector<std::string>& dirs, const fs::path& out) {
  if (dirs.size() < 2) throw InputError("--compare: give at least two evaluation folders");
  const EvalConfig first = read_config(dirs[0]);
  EvalConfig c = first;
  c.algos.clear();
  c.model_path.clear();
  std::vector<EvalRow> all, references;
  for (const std::string& d : dirs) {
    const EvalConfig ci = read_config(d);
    if (ci.cases != first.cases || ci.sizes != first.sizes || ci.instances != first.instances ||
        ci.time_limit_s != first.time_limit_s || ci.slew_power_w != first.slew_power_w)
      throw InputError((fs::path(d) / "config.json").string() + ": its grid (cases, sizes, instances, time limit, "
                       "slew power) differs from that of " + dirs[0]);
    if (std::find(ci.algos.begin(), ci.algos.end(), "dqn") == ci.algos.end())
      throw InputError((fs::path(d) / "config.json").string() + ": this evaluation has no dqn rows to compare");
    const fs::path norm = fs::path(d).lexically_normal();
    const std::string label = (norm.has_filename() ? norm : norm.parent_path()).filename().string();
    if (std::find(c.algos.begin(), c.algos.end(), label) != c.algos.end())
      throw InputError("--compare: two folders are named '" + label + "'; the series are named after them");
    std::set<TaskKey> done;
    const std::vector<EvalRow> rows = complete_rows(read_eval_csv((fs::path(d) / "results.csv").string()), ci, &done);
    if (done.size() != evaluation_tasks(ci).size())
      throw InputError(d + ": " + std::to_string(evaluation_tasks(ci).size() - done.size()) +
                       " instances are unfinished; run that evaluation again (it resumes)");
    for (EvalRow r : rows) {
      if (r.algo == "dqn") {
        r.algo = label;
        all.push_back(r);
      } else if (&d == &dirs[0]) {
        references.push_back(r);
      }
    }
    c.algos.push_back(label);
  }
  for (const std::string& a : first.algos)
    if (a != "dqn") c.algos.push_back(a);
  all.insert(all.end(), references.begin(), references.end());
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw OutputError(out.string() + ": cannot create the output folder (" + ec.message() + ")");
  write_file_atomic((out / "results.csv").string(), rows_text(all));
  write_file_atomic((out / "summary.md").string(), eval_summary_markdown(all, c, 0.0));
  write_charts(out, all, c);
  std::printf("compared %zu models -> %s, %s\n", dirs.size(), (out / "results.csv").c_str(), (out / "summary.md").c_str());
  return 0;
}

}  // namespace

Runner add_evaluate(CLI::App& app) {
  struct Options {
    EvalConfig config;
    std::string output, shard;
    std::vector<std::string> compare;
    bool merge = false;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("evaluate", "Run the paper's evaluation grid (resumable, shardable)");
  sub->add_option("--cases", opt->config.cases, "Test cases (1..4)")->delimiter(',')->default_str("1,2,3,4");
  sub->add_option("--sizes", opt->config.sizes, "Instance sizes N")->delimiter(',')->default_str("40,60,80,100");
  sub->add_option("--instances", opt->config.instances, "Instances per case and size")->default_val(200);
  sub->add_option("--algos", opt->config.algos, "Algorithms")->delimiter(',')->default_str(
      "max-resolution,max-targets,greedy,exact");
  sub->add_option("--time-limit", opt->config.time_limit_s, "exact: seconds per instance")->default_val(60.0);
  sub->add_option("--slew-power", opt->config.slew_power_w, "Power while slewing, W")->default_val(100.0);
  sub->add_option("--model", opt->config.model_path, "dqn: model file (default: the shipped N = 40 model)");
  sub->add_option("-o,--output", opt->output, "Results folder")->required();
  sub->add_option("--shard", opt->shard, "Run only slice K of M (K/M, 1-based), e.g. a job array's task");
  auto* merge_flag = sub->add_flag("--merge", opt->merge, "Join the shard files of the folder into results.csv and summary.md");
  sub->add_option("--threads", opt->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 256));
  sub->add_option("--compare", opt->compare,
                  "Finished evaluation folders of dqn with different models: their dqn rows side by side (the "
                  "paper's Fig. 4), named after the folders, into -o")
      ->delimiter(',')
      ->excludes(merge_flag);
  return [opt] {
    if (!opt->compare.empty()) return compare(opt->compare, opt->output);
    if (opt->merge) return merge(opt->output);
    if (auto e = find_error_in_eval_config(opt->config)) throw InputError(*e);
    int k = 0, m = 0;
    if (!opt->shard.empty()) {
      char tail = 0;
      if (std::sscanf(opt->shard.c_str(), "%d/%d%c", &k, &m, &tail) != 2 || m < 1 || k < 1 || k > m)
        throw InputError("--shard " + opt->shard + ": expected K/M with 1 <= K <= M");
    }
    const int threads = opt->threads > 0 ? opt->threads : std::max(1, omp_get_num_procs());
    return run_grid(opt->config, opt->output, k, m, threads);
  };
}

}  // namespace aeos::cli
