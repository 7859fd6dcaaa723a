#include "core/learn/model_meta.hpp"

#include <set>

#include "core/io/errors.hpp"

namespace aeos {

namespace {

// The architecture and preset fields, shared by the meta record and the manifest.
void read_architecture(JsonObjectReader& r, DqnModelInfo& m) {
  m.preset = r.string("preset");
  const int expected = preset_feature_count(m.preset);
  if (expected == 0) r.fail("preset", unknown_preset_message(m.preset));
  m.features = static_cast<int>(r.integer("features", 1, 1024));
  if (m.features != expected)
    r.fail("features", std::to_string(m.features) + " node features, but preset '" + m.preset + "' uses " +
                           std::to_string(expected));
  m.hidden = static_cast<int>(r.integer("hidden", 1, 4096));
  m.heads = static_cast<int>(r.integer("heads", 1, 64));
}

// The same ranges `aeos train` enforces (find_error_in_train_settings), reported at the key.
TrainSettings read_settings(JsonObjectReader& r) {
  TrainSettings s;
  s.scenario_case = static_cast<int>(r.integer("case", -1000000, 1000000));
  s.epsilon0 = r.number("epsilon0");
  s.epsilon_decay = r.number("epsilon_decay");
  s.epsilon_min = r.number("epsilon_min");
  s.gamma = r.number("gamma");
  s.learning_rate = r.number("lr");
  s.batch_size = static_cast<int>(r.integer("batch", -1000000, 1000000));
  s.replay_capacity = static_cast<int>(r.integer("replay", -1000000000, 1000000000));
  s.penalty = r.number("penalty");
  if (auto e = find_error_in_train_settings(s)) r.fail(e->key, e->message);
  r.finish();
  return s;
}

// The training facts; the manifest names two of them differently ("train_n", "episodes").
void read_training(JsonObjectReader& r, DqnModelInfo& m, const char* n_key) {
  m.train_n = static_cast<int>(r.integer(n_key, 1, 100000));
  m.train_episodes = static_cast<int>(r.integer("episodes", 0, 100000000));
  m.train_seed = r.unsigned_integer("seed");
  JsonObjectReader settings = r.object("settings");
  m.settings = read_settings(settings);
  m.train_wall_s = r.number("wall_s");
  if (m.train_wall_s < 0.0) r.fail("wall_s", "a wall time cannot be negative");
  m.final_loss = r.number("final_loss");
  if (m.final_loss < 0.0) r.fail("final_loss", "an MSE loss cannot be negative");
  m.commit = r.string("commit");
}

}  // namespace

int preset_feature_count(const std::string& preset) { return preset == "paper" ? 3 : 0; }

Json train_settings_to_json(const TrainSettings& s) {
  return {{"case", s.scenario_case}, {"epsilon0", s.epsilon0}, {"epsilon_decay", s.epsilon_decay},
          {"epsilon_min", s.epsilon_min}, {"gamma", s.gamma}, {"lr", s.learning_rate},
          {"batch", s.batch_size}, {"replay", s.replay_capacity}, {"penalty", s.penalty}};
}

std::string unknown_preset_message(const std::string& preset) {
  return "unknown preset '" + preset + "' (known: paper)";
}

Json model_meta_to_json(const DqnModelInfo& i) {
  return {{"format", kModelFormat},
          {"preset", i.preset},
          {"features", i.features},
          {"hidden", i.hidden},
          {"heads", i.heads},
          {"train",
           {{"n", i.train_n},
            {"episodes", i.train_episodes},
            {"seed", i.train_seed},
            {"settings", train_settings_to_json(i.settings)},
            {"wall_s", i.train_wall_s},
            {"final_loss", i.final_loss},
            {"commit", i.commit}}}};
}

DqnModelInfo model_meta_from_json(const Json& meta, const std::string& where) {
  if (!meta.is_object()) throw InputError(where + ": expected a JSON object, got " + json_type_name(meta));
  JsonObjectReader r(meta, where, "");
  const std::string format = r.string("format");
  if (format != kModelFormat)
    r.fail("format", "'" + format + "' is not a model format this build reads (expected '" + kModelFormat + "')");
  DqnModelInfo m;
  read_architecture(r, m);
  JsonObjectReader t = r.object("train");
  read_training(t, m, "n");
  t.finish();
  r.finish();
  return m;
}

Json manifest_to_json(const std::vector<ManifestEntry>& models) {
  Json list = Json::array();
  for (const ManifestEntry& e : models) {
    const DqnModelInfo& i = e.info;
    list.push_back({{"file", e.file},
                    {"preset", i.preset},
                    {"features", i.features},
                    {"hidden", i.hidden},
                    {"heads", i.heads},
                    {"train_n", i.train_n},
                    {"episodes", i.train_episodes},
                    {"seed", i.train_seed},
                    {"settings", train_settings_to_json(i.settings)},
                    {"wall_s", i.train_wall_s},
                    {"final_loss", i.final_loss},
                    {"commit", i.commit}});
  }
  return {{"format", kManifestFormat}, {"models", list}};
}

std::vector<ManifestEntry> manifest_from_json(const Json& manifest, const std::string& where) {
  if (!manifest.is_object()) throw InputError(where + ": expected a JSON object, got " + json_type_name(manifest));
  JsonObjectReader r(manifest, where, "");
  const std::string format = r.string("format");
  if (format != kManifestFormat)
    r.fail("format", "'" + format + "' is not a manifest format this build reads (expected '" + kManifestFormat + "')");
  const Json& list = r.array("models");
  std::vector<ManifestEntry> out;
  std::set<std::string> files;
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string path = "models[" + std::to_string(k) + "]";
    if (!list[k].is_object()) r.fail(path, "expected an object, got " + json_type_name(list[k]));
    JsonObjectReader e(list[k], where, path);
    ManifestEntry m;
    m.file = e.string("file");
    if (m.file.empty() || m.file.find('/') != std::string::npos || m.file == "." || m.file == "..")
      e.fail("file", "'" + m.file + "' is not a plain file name (models sit beside the manifest)");
    if (!files.insert(m.file).second) e.fail("file", "'" + m.file + "' is listed twice");
    read_architecture(e, m.info);
    read_training(e, m.info, "train_n");
    e.finish();
    out.push_back(std::move(m));
  }
  r.finish();
  return out;
}

}  // namespace aeos
