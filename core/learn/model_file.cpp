#include "core/learn/model_file.hpp"

#include <cstdio>
#include <filesystem>

#include "core/io/errors.hpp"
#include "core/scenario/json_reader.hpp"

namespace aeos::learn {

bool is_known_preset(const std::string& preset) { return preset == "paper"; }

FeatureSet preset_features(const std::string& preset) {
  if (preset == "paper") return FeatureSet::kPaper;
  throw InputError("unknown preset '" + preset + "' (known: paper)");
}

void save_model(const std::string& path, QNetwork& net, const DqnModelInfo& info) {
  const Json meta = {{"format", kModelFormat},
                     {"preset", info.preset},
                     {"features", info.features},
                     {"hidden", info.hidden},
                     {"heads", info.heads},
                     {"train",
                      {{"n", info.train_n},
                       {"episodes", info.train_episodes},
                       {"seed", info.train_seed},
                       {"wall_s", info.train_wall_s},
                       {"final_loss", info.final_loss},
                       {"commit", info.commit}}}};
  torch::serialize::OutputArchive archive;
  net->save(archive);
  archive.write("aeos_meta", c10::IValue(meta.dump()));
  const std::string tmp = path + ".tmp";
  try {
    archive.save_to(tmp);
  } catch (const c10::Error& e) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot write the model (" + e.what_without_backtrace() + ")");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot write the model (" + ec.message() + ")");
  }
}

LoadedModel load_model(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such model file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw InputError(path + ": not an AEOS model file (torch cannot read it: " +
                     std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  }
  c10::IValue meta_value;
  if (!archive.try_read("aeos_meta", meta_value) || !meta_value.isString())
    throw InputError(path + ": not an AEOS model file (it has no aeos_meta record)");
  const Json meta = parse_json_text(meta_value.toStringRef(), path + " (aeos_meta)");
  const std::string where = path + " (aeos_meta)";
  JsonObjectReader r(meta, where, "");
  const std::string format = r.string("format");
  if (format != kModelFormat)
    r.fail("format", "'" + format + "' is not a model format this build reads (expected '" + kModelFormat + "')");
  LoadedModel m;
  m.info.preset = r.string("preset");
  if (!is_known_preset(m.info.preset)) r.fail("preset", "unknown preset '" + m.info.preset + "' (known: paper)");
  m.features = preset_features(m.info.preset);
  m.info.features = static_cast<int>(r.integer("features", 1, 1024));
  if (m.info.features != feature_count(m.features))
    r.fail("features", std::to_string(m.info.features) + " node features, but preset '" + m.info.preset +
                           "' uses " + std::to_string(feature_count(m.features)));
  m.info.hidden = static_cast<int>(r.integer("hidden", 1, 4096));
  m.info.heads = static_cast<int>(r.integer("heads", 1, 64));
  {
    JsonObjectReader t = r.object("train");
    m.info.train_n = static_cast<int>(t.integer("n", 1, 100000));
    m.info.train_episodes = static_cast<int>(t.integer("episodes", 0, 100000000));
    m.info.train_seed = t.unsigned_integer("seed");
    m.info.train_wall_s = t.number("wall_s");
    m.info.final_loss = t.number("final_loss");
    m.info.commit = t.string("commit");
    t.finish();
  }
  r.finish();
  m.net = QNetwork(NetConfig{m.info.features, m.info.hidden, m.info.heads});
  std::vector<std::pair<std::string, std::vector<int64_t>>> shapes;
  for (const auto& p : m.net->named_parameters()) shapes.emplace_back(p.key(), p.value().sizes().vec());
  std::string problem;
  try {
    m.net->load(archive);  // replaces tensors, whatever their shape: compare them afterwards
  } catch (const c10::Error& e) {
    problem = std::string(e.what_without_backtrace()).substr(0, 160);
  }
  if (problem.empty()) {
    // Keep the dictionary alive: find() points into it (a temporary here was a use-after-free
    // that AddressSanitizer found on every model load).
    const auto params = m.net->named_parameters();
    for (const auto& [name, shape] : shapes) {
      const auto* p = params.find(name);
      if (!p || p->sizes().vec() != shape) {
        problem = "parameter '" + name + "' has shape " + (p ? c10::str(p->sizes()) : std::string("none"));
        break;
      }
    }
  }
  if (!problem.empty())
    throw InputError(path + ": the weights do not match the architecture its metadata declares (" + problem + ")");
  m.net->eval();
  return m;
}

}  // namespace aeos::learn
