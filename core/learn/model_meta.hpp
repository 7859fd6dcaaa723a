// The metadata of a model file (its "aeos_meta" record) and the manifest of shipped models
// (assets/models/manifest.json), as JSON. Torch-free on purpose: aeos_core builds it, so the
// libFuzzer target (tests/fuzz/fuzz_model_meta.cpp) and `aeos models --check` need no LibTorch.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/learn/dqn.hpp"
#include "core/scenario/json_reader.hpp"

namespace aeos {

// Version 2 records the training settings (TrainSettings); version-1 files did not, and are refused.
inline constexpr const char* kModelFormat = "aeos-dqn/2";
inline constexpr const char* kManifestFormat = "aeos-models/2";

/// Node features of a preset, or 0 for a preset this build does not know.
int preset_feature_count(const std::string& preset);
/// "unknown preset 'x' (known: paper)": the one wording for the CLI, model files and the manifest.
std::string unknown_preset_message(const std::string& preset);

/// A training setting out of its range: its key (as in model files; the CLI option is "--" + key)
/// and what is wrong.
struct SettingError {
  std::string key, message;
};
std::optional<SettingError> find_error_in_train_settings(const TrainSettings& s);
/// The settings as JSON ("case", "epsilon0", ..., "penalty"): model files, the manifest and checkpoints.
Json train_settings_to_json(const TrainSettings& s);

/// The "aeos_meta" record of a model file.
Json model_meta_to_json(const DqnModelInfo& info);
/// Strict: every key, its type and range; a known format and preset; the preset's feature count.
/// Throws InputError naming `where` and the key.
DqnModelInfo model_meta_from_json(const Json& meta, const std::string& where);

struct ManifestEntry {
  std::string file;   ///< model file name, beside the manifest
  DqnModelInfo info;
  bool operator==(const ManifestEntry&) const = default;
};
Json manifest_to_json(const std::vector<ManifestEntry>& models);
/// Strict like model_meta_from_json; file names must be plain names (no folder) and unique.
std::vector<ManifestEntry> manifest_from_json(const Json& manifest, const std::string& where);

}  // namespace aeos
