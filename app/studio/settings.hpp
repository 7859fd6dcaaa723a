// What the studio remembers between runs: window size, UI scale and the last files opened, in a
// small JSON file ($XDG_CONFIG_HOME/aeos-studio/settings.json, else ~/.config/...). A missing file
// gives the defaults; a broken one is reported once and replaced on exit, never a crash.
#pragma once
#include <string>
#include <vector>

namespace aeos::studio {

struct Settings {
  int window_width = 1600, window_height = 900;
  float ui_scale = 0.0f;  ///< 0: follow the monitor's content scale
  std::vector<std::string> recent_files;  ///< most recent first, at most 8
  std::string model_path;                 ///< last dqn model picked (empty: the shipped default)
};

/// The default settings file path (empty when neither XDG_CONFIG_HOME nor HOME is set).
std::string default_settings_path();
/// Reads `path`; on a missing file returns the defaults; on a malformed one returns the defaults
/// and sets *warning to a sentence naming the file and the problem.
Settings load_settings(const std::string& path, std::string* warning);
/// Writes atomically (creates the folder). Throws OutputError.
void save_settings(const std::string& path, const Settings& s);
/// Puts `file` first in the recent list.
void remember_file(Settings& s, const std::string& file);

}  // namespace aeos::studio
