#include "app/studio/script.hpp"

#include <cmath>
#include <set>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"

namespace aeos::studio {

namespace {

void expect(bool ok, const std::string& where, const std::string& what) {
  if (!ok) throw InputError(where + ": " + what);
}

void check_arg(const ScriptStep& s) {
  const Json& a = s.arg;
  const std::string w = s.where + " '" + s.op + "'";
  if (s.op == "export_video" && a.is_object()) {
    expect(a.contains("path") && a["path"].is_string(), w, "expects a path or {\"path\": P[, \"from\", \"to\", \"speed\", \"width\", \"height\"]}");
    for (const auto& [k, v] : a.items())
      expect(k == "path" || ((k == "from" || k == "to" || k == "speed" || k == "width" || k == "height") && v.is_number()), w,
             "key '" + k + "' is not one of path, from, to, speed, width, height (numbers)");
  } else if (s.op == "load" || s.op == "run" || s.op == "panel" || s.op == "screenshot" || s.op == "export_json" ||
             s.op == "export_csv" || s.op == "save_instance" || s.op == "export_video") {
    expect(a.is_string() && !a.get<std::string>().empty(), w, "expects a non-empty string");
  } else if (s.op == "time" || s.op == "zoom") {
    expect(a.is_number() && std::isfinite(a.get<double>()), w, "expects a finite number");
  } else if (s.op == "select" || s.op == "hover" || s.op == "frames") {
    expect(a.is_number_integer(), w, "expects an integer");
  } else if (s.op == "follow" || s.op == "run_all") {
    expect(a.is_boolean(), w, "expects true or false");
  } else if (s.op == "timeline" || s.op == "mouse") {
    expect(a.is_array() && a.size() == 2 && a[0].is_number() && a[1].is_number(), w, "expects [number, number]");
  } else if (s.op == "generate") {
    expect(a.is_object(), w, "expects {\"n\": N, \"seed\": S}");
    for (const auto& [k, v] : a.items())
      expect((k == "n" || k == "seed") && v.is_number_integer() && v.get<long long>() >= 0, w,
             "key '" + k + "' is not 'n' or 'seed' with a non-negative integer");
  } else if (s.op == "show") {
    expect(a.is_object() && a.contains("a") && a["a"].is_string(), w, "expects {\"a\": NAME[, \"b\": NAME, \"side_by_side\": BOOL]}");
  } else if (s.op == "play" || s.op == "measure") {
    expect(a.is_object() && a.contains("frames") && a["frames"].is_number_integer() && a["frames"].get<int>() > 0, w,
           "expects {\"frames\": N > 0[, \"speed\": X]}");
  } else if (s.op == "evaluate") {
    expect(a.is_object() && a.contains("algos") && a["algos"].is_array(), w,
           "expects {\"case\": K, \"instances\": M, \"algos\": [...]}");
  } else {
    throw InputError(s.where + ": unknown step '" + s.op +
                     "' (known: load panel generate run run_all show time select hover zoom follow timeline mouse play frames "
                     "measure evaluate export_json export_csv export_video save_instance screenshot)");
  }
}

}  // namespace

std::vector<ScriptStep> load_script(const std::string& path) {
  const Json j = parse_json_text(read_text_file(path), path);
  expect(j.is_object(), path, "a script is a JSON object");
  expect(j.contains("format") && j["format"] == "aeos-studio-script/1", path,
         "key 'format': expected 'aeos-studio-script/1'");
  expect(j.contains("steps") && j["steps"].is_array(), path, "key 'steps': expected an array of steps");
  std::vector<ScriptStep> out;
  for (size_t i = 0; i < j["steps"].size(); ++i) {
    const Json& s = j["steps"][i];
    const std::string where = path + ": steps[" + std::to_string(i) + "]";
    expect(s.is_object() && s.size() == 1, where, "each step is an object with exactly one key");
    ScriptStep step{s.begin().key(), s.begin().value(), where};
    check_arg(step);
    out.push_back(std::move(step));
  }
  return out;
}

}  // namespace aeos::studio
