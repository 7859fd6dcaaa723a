#include "app/studio/settings.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"

namespace aeos::studio {

std::string default_settings_path() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x != nullptr && *x != '\0')
    return std::string(x) + "/aeos-studio/settings.json";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0')
    return std::string(h) + "/.config/aeos-studio/settings.json";
  return "";
}

Settings load_settings(const std::string& path, std::string* warning) {
  Settings s;
  if (path.empty() || !std::filesystem::exists(path)) return s;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_text_file(path));
    const auto& w = j.at("window");
    s.window_width = std::clamp(w.at("width").get<int>(), 320, 16384);
    s.window_height = std::clamp(w.at("height").get<int>(), 240, 16384);
    s.ui_scale = std::clamp(j.at("ui_scale").get<float>(), 0.0f, 4.0f);
    for (const auto& f : j.at("recent_files")) s.recent_files.push_back(f.get<std::string>());
    if (s.recent_files.size() > 8) s.recent_files.resize(8);
    s.model_path = j.at("model_path").get<std::string>();
  } catch (const std::exception& e) {
    if (warning != nullptr) *warning = path + ": ignored (" + e.what() + "); it will be rewritten on exit";
    return Settings{};
  }
  return s;
}

void save_settings(const std::string& path, const Settings& s) {
  if (path.empty()) return;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir.string() + ": cannot create the settings folder (" + ec.message() + ")");
  nlohmann::json j;
  j["format"] = "aeos-studio-settings/1";
  j["window"] = {{"width", s.window_width}, {"height", s.window_height}};
  j["ui_scale"] = s.ui_scale;
  j["recent_files"] = s.recent_files;
  j["model_path"] = s.model_path;
  write_file_atomic(path, j.dump(2) + "\n");
}

void remember_file(Settings& s, const std::string& file) {
  std::string abs = file;
  std::error_code ec;
  const auto p = std::filesystem::absolute(file, ec);
  if (!ec) abs = p.lexically_normal().string();
  s.recent_files.erase(std::remove(s.recent_files.begin(), s.recent_files.end(), abs), s.recent_files.end());
  s.recent_files.insert(s.recent_files.begin(), abs);
  if (s.recent_files.size() > 8) s.recent_files.resize(8);
}

}  // namespace aeos::studio
