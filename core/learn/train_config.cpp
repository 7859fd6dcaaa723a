// Checks of training settings, shared by `aeos train` and the model-file reader (torch-free, in
// aeos_core, so the model metadata fuzzer checks the same ranges training enforces).
#include <string>

#include "core/learn/model_meta.hpp"

namespace aeos {

std::optional<SettingError> find_error_in_train_settings(const TrainSettings& s) {
  auto in01 = [](double x) { return x >= 0.0 && x <= 1.0; };  // false for NaN
  if (s.scenario_case < 1 || s.scenario_case > 4) return SettingError{"case", "must be 1..4"};
  if (!in01(s.epsilon0)) return SettingError{"epsilon0", "must lie in [0, 1]"};
  if (!(s.epsilon_decay > 0.0 && s.epsilon_decay <= 1.0)) return SettingError{"epsilon_decay", "must lie in (0, 1]"};
  if (!in01(s.epsilon_min)) return SettingError{"epsilon_min", "must lie in [0, 1]"};
  if (!in01(s.gamma)) return SettingError{"gamma", "must lie in [0, 1]"};
  if (!(s.learning_rate > 0.0 && s.learning_rate < 1e300)) return SettingError{"lr", "must be positive and finite"};
  if (s.batch_size < 1 || s.batch_size > 4096) return SettingError{"batch", "must be in [1, 4096]"};
  if (s.replay_capacity < s.batch_size || s.replay_capacity > 100000000)
    return SettingError{"replay", "must hold at least one batch (and at most 10^8 transitions)"};
  if (!(s.penalty >= -10.0 && s.penalty <= 0.0)) return SettingError{"penalty", "must lie in [-10, 0]"};
  return std::nullopt;
}

std::optional<std::string> find_error_in_train_config(const TrainConfig& c) {
  if (c.n < 2 || c.n > 1000) return "--n: " + std::to_string(c.n) + " is outside [2, 1000]";
  if (c.episodes < 1) return "--episodes: must be at least 1";
  if (preset_feature_count(c.preset) == 0) return "--preset: " + unknown_preset_message(c.preset);
  if (c.seed >= (uint64_t{1} << 30)) return "--seed: must be below 2^30 (training seeds stay below 2^62)";
  if (c.threads < 1 || c.threads > 256) return "--threads: must be in [1, 256]";
  if (auto e = find_error_in_train_settings(c)) return "--" + e->key + ": " + e->message;
  if (c.hidden < 1 || c.heads < 1) return "hidden width and heads must be positive";
  if (c.checkpoint_every < 1) return "--checkpoint-every: must be at least 1";
  if (c.output.empty()) return "-o: an output model file is required";
  return std::nullopt;
}

uint64_t training_seed(uint64_t seed, int episode) { return (seed << 32) + static_cast<uint64_t>(episode); }

}  // namespace aeos
