// The paper's evaluation grid (Sec. VI): cases x sizes x instances, every algorithm on every
// instance, one row of metrics each. Rows are journaled to CSV as instances finish, so a run can
// be interrupted and resumed, or split into shards for a cluster and merged.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/schedule/metrics.hpp"

namespace aeos {

struct EvalConfig {
  std::vector<int> cases{1, 2, 3, 4};
  std::vector<int> sizes{40, 60, 80, 100};
  int instances = 200;
  std::vector<std::string> algos{"max-resolution", "max-targets", "greedy", "exact"};
  double time_limit_s = 60.0;   ///< for `exact` (also used for the optimum of every instance)
  double slew_power_w = 100.0;
  std::string model_path;       ///< for `dqn` (empty: the shipped default)
  bool operator==(const EvalConfig&) const = default;
};

/// Problems with a configuration, as a sentence, or nothing.
std::optional<std::string> find_error_in_eval_config(const EvalConfig& c);

/// Seed of evaluation instance `index` of (case, N): 2^62 + case 2^40 + N 2^20 + index. Training
/// seeds (issue 4) stay below 2^62, so the two sets can never meet. N and index must be < 2^20.
uint64_t evaluation_seed(int case_id, int n, int index);

struct EvalTask {
  int case_id = 0, n = 0, index = 0;
  bool operator==(const EvalTask&) const = default;
};
/// Every task of the grid in a fixed order: case, then size, then index.
std::vector<EvalTask> evaluation_tasks(const EvalConfig& c);
/// The tasks of shard k of m (1-based): every m-th task starting at k - 1.
std::vector<EvalTask> shard_tasks(const std::vector<EvalTask>& all, int k, int m);

struct EvalRow {
  EvalTask task;
  uint64_t seed = 0;
  std::string algo;
  ScheduleMetrics metrics;   ///< optimum filled when exact proved it
  double upper_bound = 0.0;  ///< exact's bound on the optimum (= optimum when proven)
  double time_s = 0.0;       ///< the algorithm's own run time
  bool operator==(const EvalRow& o) const;
};

/// Generates the task's instance and runs every algorithm of the config on it (exact once, for
/// the optimum, whether or not it is in the list).
std::vector<EvalRow> evaluate_task(const EvalTask& task, const EvalConfig& c);

std::string eval_csv_header();
std::string eval_row_to_csv(const EvalRow& r);
/// Parses one CSV line; throws InputError naming file and line.
EvalRow eval_row_from_csv(const std::string& line, const std::string& file, int line_no);

/// Reads a results file. A last line without its newline (a run killed mid-write) is dropped and
/// reported in *dropped_partial; every other malformed line is an InputError.
std::vector<EvalRow> read_eval_csv(const std::string& path, bool* dropped_partial = nullptr);

/// Markdown summary: per case, size and algorithm the mean and 95 % interval of each metric, and
/// the comparisons the paper quotes against each baseline and against the optimum.
std::string eval_summary_markdown(const std::vector<EvalRow>& rows, const EvalConfig& c, double wall_s);

}  // namespace aeos
