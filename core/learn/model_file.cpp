#include "core/learn/model_file.hpp"

#include <cstdio>
#include <filesystem>

#include "core/io/errors.hpp"
#include "core/scenario/json_reader.hpp"

namespace aeos::learn {

FeatureSet preset_features(const std::string& preset) {
  if (preset == "paper") return FeatureSet::kPaper;
  throw InputError(unknown_preset_message(preset));
}

void save_model(const std::string& path, QNetwork& net, const DqnModelInfo& info) {
  const Json meta = model_meta_to_json(info);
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
  const std::string where = path + " (aeos_meta)";
  LoadedModel m;
  m.info = model_meta_from_json(parse_json_text(meta_value.toStringRef(), where), where);
  m.features = preset_features(m.info.preset);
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
