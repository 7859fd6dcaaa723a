// The learned scheduler: a GAT + DQN agent (Sec. V, Algorithm 1, Table II) behind a plain interface.
// No torch header is visible from here; everything torch lives in core/learn/*.cpp.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/schedule/schedulers.hpp"

namespace aeos {

/// The learning settings a model's numbers depend on, beyond its architecture and preset. Defaults
/// are the paper's (Table II) and ours where it gives none (docs/model.md, "Learning"); every model
/// file records them, so a model trained with another penalty or learning rate says so.
struct TrainSettings {
  int scenario_case = 1;           ///< training conditions: case 1 (Sec. VI)
  double epsilon0 = 1.0, epsilon_decay = 0.999, epsilon_min = 0.01;  ///< Table II
  double gamma = 0.999;            ///< Table II
  double learning_rate = 5e-5;     ///< Table II (Adam)
  int batch_size = 64;             ///< Table II
  int replay_capacity = 20000;     ///< transitions kept (the paper gives no size)
  double penalty = -0.1;           ///< reward of an action with profit 0 (the paper gives none)
  bool operator==(const TrainSettings&) const = default;
};

/// Training settings. Defaults are the paper's ("paper" preset, Table II); the few the paper
/// leaves open are documented in docs/model.md, "Learning".
struct TrainConfig : TrainSettings {
  int n = 40;                      ///< targets per training instance
  int episodes = 5000;             ///< Table II
  std::string preset = "paper";
  uint64_t seed = 1;               ///< network init, instances (seed 2^32 + episode) and exploration
  int threads = 1;                 ///< 1: serial; 2+: the two halves of each minibatch side by side (docs/model.md, "Learning")
  int hidden = 32, heads = 1;      ///< GAT width per head and head count
  int checkpoint_every = 100;      ///< episodes between checkpoints
  std::string output;              ///< model file; the checkpoint is output + ".ckpt"
  bool resume = false;             ///< continue from output + ".ckpt" if it exists
};

std::optional<std::string> find_error_in_train_config(const TrainConfig& c);

/// Seed of training instance `episode`: seed * 2^32 + episode, below 2^62 (evaluation seeds are
/// above), so training never sees an evaluation instance.
uint64_t training_seed(uint64_t seed, int episode);

struct EpisodeLog {
  int episode = 0;            ///< 1-based
  double epsilon = 0.0;       ///< exploration rate used in this episode
  int steps = 0;
  double episode_return = 0.0;
  double mean_loss = 0.0;     ///< mean MSE over this episode's minibatch updates (0 if none)
  long long updates = 0;      ///< minibatch updates so far
  double wall_s = 0.0;        ///< since the start of this run
};

struct TrainSummary {
  int episodes = 0;
  long long transitions = 0;
  double wall_s = 0.0;                 ///< this run (a resumed run counts from its restart)
  double total_wall_s = 0.0;           ///< all runs of this training, resumed ones included
  double transitions_per_s = 0.0;
  double final_loss = 0.0;             ///< mean loss over the last 100 episodes
  int threads = 0;
  int resumed_from_episode = 0;
};

/// Algorithm 1. Calls on_episode after every episode; writes output (atomically) at the end and
/// a resumable checkpoint every checkpoint_every episodes, plus output + ".loss.csv".
TrainSummary train_dqn(const TrainConfig& c, const std::function<void(const EpisodeLog&)>& on_episode);

struct DqnModelInfo {
  std::string preset;
  int features = 0, hidden = 0, heads = 0;
  int train_n = 0, train_episodes = 0;
  uint64_t train_seed = 0;
  TrainSettings settings;     ///< as trained (a file records every one of them)
  double train_wall_s = 0.0, final_loss = 0.0;
  std::string commit;
  bool operator==(const DqnModelInfo&) const = default;
};

/// A trained model for greedy inference.
class DqnPolicy {
 public:
  /// Throws InputError naming the file for anything that is not a model of a known architecture.
  static std::shared_ptr<const DqnPolicy> load(const std::string& path);
  /// Greedy episode: always the available node of highest Q.
  Schedule schedule(const SchedulingGraph& graph) const;
  const DqnModelInfo& info() const;
  ~DqnPolicy();

 private:
  struct Impl;
  explicit DqnPolicy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The shipped N = 40 model (assets/models/dqn-n40.pt), found next to the executable's install
/// or in the source tree; AEOS_MODEL overrides it.
std::string default_model_path();

/// Adds "dqn" to run_scheduler() and scheduler_names(); SchedulerOptions::model_path picks the
/// model (default_model_path() when empty). Loaded models are cached per path.
void register_dqn_scheduler();

}  // namespace aeos
