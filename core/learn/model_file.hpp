// Model files of the learned scheduler (torch; core/learn only): the weights plus an "aeos_meta"
// record (format tag "aeos-dqn/1", preset, architecture and training facts as JSON).
#pragma once
#include <string>

#include "core/learn/batch.hpp"
#include "core/learn/dqn.hpp"
#include "core/learn/model_meta.hpp"
#include "core/learn/network.hpp"

namespace aeos::learn {

FeatureSet preset_features(const std::string& preset);  ///< throws InputError for unknown presets

/// Writes the model through a temporary file and rename.
void save_model(const std::string& path, QNetwork& net, const DqnModelInfo& info);

struct LoadedModel {
  QNetwork net{nullptr};
  DqnModelInfo info;
  FeatureSet features = FeatureSet::kPaper;
};
LoadedModel load_model(const std::string& path);

}  // namespace aeos::learn
