// Scripted studio runs (`aeos-studio --script steps.json`): a list of steps, each an object with
// one key, run in order between frames, so a script drives the same code paths as the mouse and the
// panels. Used by the CTest check under Xvfb and to take the screenshots in docs/.
//
//   {"format": "aeos-studio-script/1", "steps": [
//     {"load": "scenarios/case1.json"}, {"panel": "run"}, {"generate": {"n": 100, "seed": 1}}, {"run": "greedy"}, {"run_all": true},
//     {"show": {"a": "greedy", "b": "exact", "side_by_side": true}}, {"time": 800}, {"select": 12},
//     {"hover": 12}, {"zoom": 2}, {"follow": false}, {"timeline": [600, 1000]}, {"mouse": [900, 400]},
//     {"play": {"speed": 50, "frames": 60}}, {"frames": 3}, {"measure": {"frames": 300, "speed": 40}},
//     {"evaluate": {"case": 1, "instances": 5, "algos": ["greedy", "exact"]}},
//     {"export_json": "s.json"}, {"export_csv": "s.csv"}, {"export_video": "s.mp4"}, {"save_instance": "i.json"},
//     {"screenshot": "shot.png"}]}
//
// "run", "evaluate" and "export_video" wait for their job (the window keeps drawing meanwhile).
#pragma once
#include <string>
#include <vector>

#include "core/scenario/json_reader.hpp"

namespace aeos::studio {

struct ScriptStep {
  std::string op;  ///< the step's key
  Json arg;
  std::string where;  ///< "steps.json: steps[3]" for messages
};

/// Reads and checks a script: format, known step names, argument types. Throws InputError.
std::vector<ScriptStep> load_script(const std::string& path);

}  // namespace aeos::studio
