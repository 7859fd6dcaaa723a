// The studio's state, actions and the left-hand panels. The map area and its mouse handling are in
// map_view.cpp.
#include "app/studio/studio.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <filesystem>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/learn/dqn.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/json_reader.hpp"
#include "core/scenario/scenario_json.hpp"
#include "core/schedule/check.hpp"
#include "core/schedule/schedule_json.hpp"
#include "core/schedule/schedulers.hpp"
#include "render/canvas.hpp"

namespace aeos::studio {

SceneSlot::~SceneSlot() = default;

namespace {

// Every scenario parameter, with its unit and the valid range as find_error_in_scenario
// (core/scenario/scenario.cpp) enforces it. The range text is for display; the refusal itself is
// always core's verdict on the whole scenario with the new value.
struct Field {
  const char* key;
  const char* label;
  const char* unit;
  const char* range;
  double* (*ref)(Scenario&);
};
const Field kFields[] = {
    {"orbit.altitude_km", "altitude", "km", "[150, 2000]", [](Scenario& s) { return &s.orbit.altitude_km; }},
    {"orbit.inclination_deg", "inclination", "deg", "[0, 180]", [](Scenario& s) { return &s.orbit.inclination_deg; }},
    {"orbit.raan_deg", "RAAN", "deg", "[-360, 360]", [](Scenario& s) { return &s.orbit.raan_deg; }},
    {"orbit.arg_latitude0_deg", "argument of latitude at t=0", "deg", "[-360, 360]",
     [](Scenario& s) { return &s.orbit.arg_latitude0_deg; }},
    {"observation_period_s", "observation period", "s", "(0, 0.9 orbit]",
     [](Scenario& s) { return &s.observation_period_s; }},
    {"targets.side_km", "target side", "km", "(0, 100]", [](Scenario& s) { return &s.targets.side_km; }},
    {"targets.observation_duration_s", "observation duration", "s", "(0, 60]",
     [](Scenario& s) { return &s.targets.observation_duration_s; }},
    {"targets.window_min_s", "shortest window", "s", "[duration, 600]", [](Scenario& s) { return &s.targets.window_min_s; }},
    {"agility.roll_max_deg", "roll max", "deg", "(0, 90)", [](Scenario& s) { return &s.agility.roll_max_deg; }},
    {"agility.pitch_max_deg", "pitch max", "deg", "(0, 90)", [](Scenario& s) { return &s.agility.pitch_max_deg; }},
    {"agility.yaw_max_deg", "yaw max", "deg", "(0, 180]", [](Scenario& s) { return &s.agility.yaw_max_deg; }},
    {"agility.off_nadir_max_deg", "off-nadir cone", "deg", "(0, 90]", [](Scenario& s) { return &s.agility.off_nadir_max_deg; }},
    {"imaging.gsd_nadir_m", "GSD at nadir", "m/px", "(0, 1000]", [](Scenario& s) { return &s.imaging.gsd_nadir_m; }},
    {"imaging.delta_max", "cloud fraction max", "", "(0, 1]", [](Scenario& s) { return &s.imaging.delta_max; }},
    {"clouds.altitude_km", "cloud altitude", "km", "(0, h_sat/2]", [](Scenario& s) { return &s.clouds.altitude_km; }},
    {"clouds.cell_km", "cloud cell", "km", "(0, 100]", [](Scenario& s) { return &s.clouds.cell_km; }},
    {"clouds.p_clouds", "P_clouds", "", "[0, 1]", [](Scenario& s) { return &s.clouds.p_clouds; }},
    {"clouds.cluster_km", "cloud cluster size", "km", "[cell, 1000]", [](Scenario& s) { return &s.clouds.cluster_km; }},
    {"turbulence.altitude_km", "turbulence altitude", "km", "(0, h_sat/2]", [](Scenario& s) { return &s.turbulence.altitude_km; }},
    {"turbulence.cell_km", "turbulence cell", "km", "(0, 1000]", [](Scenario& s) { return &s.turbulence.cell_km; }},
    {"turbulence.p_cn2", "P_Cn2", "", "[0, 1]", [](Scenario& s) { return &s.turbulence.p_cn2; }},
    {"turbulence.cn2_max", "Cn2 max", "m^-2/3", "(0, 1e-10]", [](Scenario& s) { return &s.turbulence.cn2_max; }},
};

constexpr int kStudioMaxTargets = 5000;  // the studio draws every target each frame
const ImVec4 kErrorColour(0.95f, 0.45f, 0.35f, 1.0f);
const ImVec4 kDimColour(0.65f, 0.70f, 0.75f, 1.0f);

std::string format_of_file(const std::string& path) {
  const Json j = parse_json_text(read_text_file(path), path);
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string())
    throw InputError(path + ": key 'format': missing (expected 'aeos-scenario/1' or 'aeos-instance/1')");
  return j["format"].get<std::string>();
}

std::vector<std::string> find_models() {
  std::vector<std::string> out;
  const std::filesystem::path dir = std::filesystem::path(default_model_path()).parent_path();
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".pt") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

Studio::Studio(Settings& settings, std::string settings_path)
    : settings_(settings), settings_path_(std::move(settings_path)), edit_(default_scenario()) {
  models_ = find_models();
  for (const std::string& a : scheduler_names()) eval_algos_[a] = a != "dqn" || !models_.empty();
  generate();
}

Studio::~Studio() {
  if (job_) job_->cancel();
  job_.reset();
}

void Studio::set_status(std::string s, bool error) {
  status_ = std::move(s);
  status_error_ = error;
}

// [SECTION] actions ---------------------------------------------------------------------------

void Studio::load_file(const std::string& path) {
  if (job_) throw InputError("a job is running; wait for it or cancel it before opening " + path);
  const std::string format = format_of_file(path);
  if (format == kScenarioFormat) {
    edit_ = load_scenario_file(path);
    field_errors_.clear();
    generate();
  } else if (format == kInstanceFormat) {
    auto inst = std::make_unique<Instance>(load_instance_file(path));
    if (inst->n_targets() > kStudioMaxTargets)
      throw InputError(path + ": " + std::to_string(inst->n_targets()) + " targets; the studio shows at most " +
                       std::to_string(kStudioMaxTargets) + " (use the aeos CLI for larger instances)");
    edit_ = inst->scenario;
    n_edit_ = inst->n_targets();
    seed_edit_ = inst->seed;
    set_instance(std::move(inst), path);
  } else {
    throw InputError(path + ": key 'format': '" + format +
                     "' is not a file the studio opens (expected 'aeos-scenario/1' or 'aeos-instance/1')");
  }
  remember_file(settings_, path);
  path_edit_ = path;
  set_status("loaded " + path);
}

void Studio::save_scenario(const std::string& path) const {
  write_file_atomic(path, scenario_to_json(edit_).dump(2) + "\n");
}

void Studio::save_instance(const std::string& path) const {
  if (!instance_) throw InputError("no instance to save");
  write_file_atomic(path, instance_to_text(*instance_));
}

void Studio::generate() {
  if (job_) throw InputError("a job is running; wait for it or cancel it first");
  if (!field_errors_.empty()) throw InputError("a scenario field is invalid: " + field_errors_.begin()->second);
  if (n_edit_ < 1 || n_edit_ > kStudioMaxTargets)
    throw InputError("N = " + std::to_string(n_edit_) + " is outside [1, " + std::to_string(kStudioMaxTargets) + "]");
  auto inst = std::make_unique<Instance>(generate_instance(edit_, n_edit_, seed_edit_));
  set_instance(std::move(inst), "generated: " + edit_.name + ", N = " + std::to_string(n_edit_) +
                                    ", seed " + std::to_string(seed_edit_));
  set_status(instance_source_);
}

void Studio::set_instance(std::unique_ptr<Instance> inst, std::string source) {
  slots_.clear();
  instance_ = std::move(inst);
  graph_ = std::make_unique<SchedulingGraph>(*instance_);
  instance_source_ = std::move(source);
  schedules_.clear();
  eval_.reset();
  show_a_.clear();
  show_b_.clear();
  view_.selected_target = -1;
  view_.hovered_target = -1;
  view_.timeline_t0_s = view_.timeline_t1_s = 0.0;
  t_s_ = 0.0;
  slots_dirty_ = true;
}

void Studio::start_scheduler(const std::string& algo) {
  if (!instance_) throw InputError("no instance: generate or load one first");
  if (job_) throw InputError("a job is running; wait for it or cancel it first");
  const auto names = scheduler_names();
  if (std::find(names.begin(), names.end(), algo) == names.end()) run_scheduler(algo, *graph_);  // throws the list
  auto out = std::make_shared<Schedule>();
  job_schedule_ = out;
  job_kind_ = "schedule:" + algo;
  SchedulerOptions opt;
  opt.time_limit_s = exact_time_limit_s_;
  opt.model_path = settings_.model_path;
  const SchedulingGraph* g = graph_.get();
  job_ = std::make_unique<Job>(algo, [g, algo, opt, out](Job::Control& c) mutable {
    c.progress = -1.0;
    c.set_status("running " + algo);
    opt.cancel = &c.cancel;
    *out = run_scheduler(algo, *g, opt);
    const std::vector<std::string> problems = check_schedule(g->instance(), *out);
    if (!problems.empty()) throw InputError(algo + " returned an infeasible schedule: " + problems.front());
    c.progress = 1.0;
    return algo + ": profit " + fmt("%.3f", out->total_profit()) + ", " + std::to_string(out->observations.size()) +
           " images, " + fmt("%.3f", out->report.wall_s) + " s";
  });
}

void Studio::run_all() {
  // One after another in the background: each finished job starts the next (take_job_result).
  const auto names = scheduler_names();
  start_scheduler(names.front());
  run_queue_.assign(names.begin() + 1, names.end());
}

void Studio::start_evaluation(int case_id, int instances, const std::vector<std::string>& algos) {
  if (!instance_) throw InputError("no instance: its N sets the evaluation's size");
  if (job_) throw InputError("a job is running; wait for it or cancel it first");
  EvalConfig c;
  c.cases = {case_id};
  c.sizes = {instance_->n_targets()};
  c.instances = instances;
  c.algos = algos;
  c.time_limit_s = exact_time_limit_s_;
  c.model_path = settings_.model_path;
  if (auto e = find_error_in_eval_config(c)) throw InputError(*e);
  auto out = std::make_shared<EvalResult>();
  out->config = c;
  job_eval_ = out;
  job_kind_ = "evaluate";
  job_ = std::make_unique<Job>("evaluation", [c, out](Job::Control& ctl) {
    const auto tasks = evaluation_tasks(c);
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < tasks.size(); ++k) {
      if (ctl.cancel.load()) throw Cancelled();
      ctl.set_status("instance " + std::to_string(k + 1) + " of " + std::to_string(tasks.size()));
      for (EvalRow& r : evaluate_task(tasks[k], c)) out->rows.push_back(std::move(r));
      ctl.progress = static_cast<double>(k + 1) / static_cast<double>(tasks.size());
    }
    out->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return "evaluation: " + std::to_string(tasks.size()) + " instances in " + fmt("%.1f", out->wall_s) + " s";
  });
}

void Studio::wait_for_job() {
  if (!job_) return;
  job_->join();
  take_job_result();
}

void Studio::cancel_job() {
  if (job_) job_->cancel();
}

void Studio::take_job_result() {
  if (!job_ || !job_->finished()) return;
  job_->join();
  if (job_->cancelled()) {
    set_status(job_->label() + ": cancelled after " + fmt("%.1f", job_->elapsed_s()) + " s");
  } else if (!job_->error().empty()) {
    set_status(job_->label() + ": " + job_->error(), true);
  } else {
    if (job_kind_.rfind("schedule:", 0) == 0) {
      const std::string algo = job_kind_.substr(9);
      schedules_[algo] = *job_schedule_;
      if (show_a_.empty() || !side_by_side_) show_a_ = algo;
      slots_dirty_ = true;
    } else if (job_kind_ == "evaluate") {
      eval_ = *job_eval_;
    }
    set_status(job_->message());
  }
  const bool failed = !job_->error().empty() || job_->cancelled();
  job_.reset();
  job_schedule_.reset();
  job_eval_.reset();
  if (failed) run_queue_.clear();
  if (!run_queue_.empty()) {
    const std::string next = run_queue_.front();
    run_queue_.erase(run_queue_.begin());
    try {
      start_scheduler(next);
    } catch (const std::exception& e) {
      run_queue_.clear();
      set_status(e.what(), true);
    }
  }
}

const Schedule* Studio::schedule_a() const {
  const auto it = schedules_.find(show_a_);
  return it == schedules_.end() ? nullptr : &it->second;
}

void Studio::set_time(double t_s) {
  const double end = instance_ ? instance_->scenario.observation_period_s : 0.0;
  t_s_ = std::clamp(t_s, 0.0, end);
}

void Studio::step_observation(int direction) {
  const Schedule* s = schedule_a();
  if (s == nullptr || s->observations.empty()) return;
  if (direction > 0) {
    for (const Observation& o : s->observations)
      if (o.node.t_s > t_s_ + 1e-6) return set_time(o.node.t_s);
  } else {
    for (auto it = s->observations.rbegin(); it != s->observations.rend(); ++it)
      if (it->node.t_s < t_s_ - 1e-6) return set_time(it->node.t_s);
  }
}

void Studio::set_zoom(double z) { view_.zoom = std::clamp(z, 0.25, 64.0); }

void Studio::set_follow(bool f) {
  if (!f && view_.follow_satellite && !slots_.empty())
    view_.center = slots_.front()->scene->satellite_strip_km(t_s_);
  view_.follow_satellite = f;
}

void Studio::select_target(int i) {
  if (!instance_ || i < -1 || i >= instance_->n_targets())
    throw InputError("target " + std::to_string(i) + " does not exist (the instance has " +
                     std::to_string(instance_ ? instance_->n_targets() : 0) + ")");
  view_.selected_target = i;
}

void Studio::show_panel(const std::string& id) {
  static const char* kPanels[] = {"scenario", "run", "compare", "evaluate", "export", "help"};
  if (std::find(std::begin(kPanels), std::end(kPanels), id) == std::end(kPanels))
    throw InputError("no panel '" + id + "' (panels: scenario run compare evaluate export help)");
  forced_panel_ = id;
}

void Studio::set_timeline(double t0_s, double t1_s) {
  view_.timeline_t0_s = t0_s;
  view_.timeline_t1_s = t1_s;
}

void Studio::set_generate_params(int n, long long seed) {
  if (n >= 0) {
    if (n < 1 || n > kStudioMaxTargets)
      throw InputError("N = " + std::to_string(n) + " is outside [1, " + std::to_string(kStudioMaxTargets) + "]");
    n_edit_ = n;
  }
  if (seed >= 0) seed_edit_ = static_cast<unsigned long long>(seed);
}

void Studio::show(const std::string& a, const std::string& b, bool side_by_side) {
  for (const std::string& name : {a, b})
    if (!name.empty() && !schedules_.count(name))
      throw InputError("no schedule '" + name + "' has been run on this instance");
  show_a_ = a;
  show_b_ = b;
  side_by_side_ = side_by_side && !b.empty();
  slots_dirty_ = true;
}

void Studio::export_schedule_json(const std::string& path) const {
  const Schedule* s = schedule_a();
  if (s == nullptr) throw InputError("no schedule shown: run a scheduler first");
  write_file_atomic(path, schedule_to_json(*instance_, *s, compute_metrics(*s)).dump(2) + "\n");
}

void Studio::export_schedule_csv(const std::string& path) const {
  const Schedule* s = schedule_a();
  if (s == nullptr) throw InputError("no schedule shown: run a scheduler first");
  write_file_atomic(path, schedule_to_csv(*s));
}

// [SECTION] frame -----------------------------------------------------------------------------

void Studio::frame(double dt_s, float fb_scale) {
  take_job_result();
  if (playing_ && instance_) {
    set_time(t_s_ + dt_s * speed_);
    if (t_s_ >= instance_->scenario.observation_period_s) playing_ = false;
  }
  keyboard();
  const ImGuiIO& io = ImGui::GetIO();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  const float left_w = std::min(430.0f * ui_scale_, 0.4f * w);
  panel_left(left_w, h);
  const float bar_h = ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetStyle().WindowPadding.y * 2.0f;
  map_area(left_w, 0.0f, w - left_w, h - bar_h, fb_scale);
  ImGui::SetNextWindowPos(ImVec2(left_w, h - bar_h));
  ImGui::SetNextWindowSize(ImVec2(w - left_w, bar_h));
  transport_bar(w - left_w);
}

// [SECTION] panels ----------------------------------------------------------------------------

namespace {
// Runs a UI action; its error becomes the status line instead of escaping the frame.
template <class F>
void guarded(Studio& st, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    st.set_status(e.what(), true);
  }
}
void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}
}  // namespace

void Studio::panel_left(float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::Begin("AEOS Studio", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground);
  if (!status_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, status_error_ ? kErrorColour : kDimColour);
    ImGui::TextWrapped("%s", status_.c_str());
    ImGui::PopStyleColor();
  }
  if (job_) {
    const double p = job_->progress();
    const std::string st = job_->status();
    if (p >= 0.0) {
      ImGui::ProgressBar(static_cast<float>(p), ImVec2(-90.0f * ui_scale_, 0), st.c_str());
    } else {
      // Unknown length: a bar that sweeps, with the elapsed time.
      const float phase = static_cast<float>(std::fmod(job_->elapsed_s() * 0.6, 1.0));
      ImGui::ProgressBar(phase, ImVec2(-90.0f * ui_scale_, 0), (st + fmt(", %.1f s", job_->elapsed_s())).c_str());
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(job_->cancel_requested());
    if (ImGui::Button("Cancel")) job_->cancel();
    ImGui::EndDisabled();
  }
  ImGui::Separator();
  // Tabs rather than one long column: each panel gets the full height. A script can pick one.
  if (ImGui::BeginTabBar("panels")) {
    auto tab = [&](const char* name, const char* id, auto&& body) {
      const ImGuiTabItemFlags flags = forced_panel_ == id ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(name, nullptr, flags)) {
        ImGui::BeginChild(id);
        body();
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    };
    tab("Scenario", "scenario", [&] { panel_scenario(); });
    tab("Run", "run", [&] {
      panel_schedulers();
      ImGui::Separator();
      panel_target();
    });
    tab("Compare", "compare", [&] { panel_compare(); });
    tab("Evaluate", "evaluate", [&] { panel_evaluation(); });
    tab("Export", "export", [&] { panel_export(); });
    tab("Help", "help", [&] {
      ImGui::TextWrapped(
          "Keys: Space play/pause, Left/Right previous/next observation, Home/End start/end of the pass, +/- zoom, "
          "F follow the satellite, Esc clear the selection.\n\nMap: drag to pan (leaves follow mode), wheel to zoom "
          "around the mouse, hover a target for its candidate times, click to select it.\n\nTimeline: drag to "
          "scrub, wheel to zoom the time axis, right-drag to pan it, double-click to show the whole pass.\n\n"
          "Drop a scenario or instance file on the window to open it.");
      ImGui::Separator();
      float scale = settings_.ui_scale;
      ImGui::SetNextItemWidth(120.0f * ui_scale_);
      if (ImGui::SliderFloat("UI scale (0 = monitor)", &scale, 0.0f, 3.0f, "%.2f")) settings_.ui_scale = scale;
      help_marker("Takes effect at the next start; remembered in the settings file.");
      ImGui::TextWrapped("settings: %s", settings_path_.empty() ? "(not saved in this run)" : settings_path_.c_str());
    });
    ImGui::EndTabBar();
  }
  forced_panel_.clear();
  ImGui::End();
}

void Studio::panel_scenario() {
  ImGui::PushID("scenario");
  static const char* kPresets[] = {"default", "case 1", "case 2", "case 3", "case 4"};
  ImGui::SetNextItemWidth(160.0f * ui_scale_);
  if (ImGui::BeginCombo("preset", "start from...")) {
    for (int k = 0; k < 5; ++k)
      if (ImGui::Selectable(kPresets[k])) {
        edit_ = k == 0 ? default_scenario() : case_scenario(k);
        field_errors_.clear();
      }
    ImGui::EndCombo();
  }
  help_marker("The embedded default and the paper's four test cases (Table I).");
  char name[128];
  std::snprintf(name, sizeof name, "%s", edit_.name.c_str());
  if (ImGui::InputText("name", name, sizeof name)) {
    if (name[0] == '\0') field_errors_["name"] = "key 'name': must not be empty";
    else edit_.name = name, field_errors_.erase("name");
  }
  std::string group;  // the key prefix of the fields above, headed once
  for (const Field& f : kFields) {
    const std::string key = f.key;
    const std::string g = key.find('.') == std::string::npos ? "" : key.substr(0, key.find('.'));
    if (g != group) {
      ImGui::TextDisabled("%s", g.empty() ? "pass" : g.c_str());
      group = g;
    }
    double v = *f.ref(edit_);
    ImGui::SetNextItemWidth(130.0f * ui_scale_);
    const bool small = std::abs(v) > 0.0 && std::abs(v) < 1e-3;
    const std::string label = std::string(f.label) + (f.unit[0] ? std::string(" (") + f.unit + ")" : "") + "##" + key;
    if (ImGui::InputDouble(label.c_str(), &v, 0.0, 0.0, small ? "%.3e" : "%.6g")) {
      Scenario trial = edit_;
      *f.ref(trial) = v;
      if (auto err = find_error_in_scenario(trial)) {
        field_errors_[key] = *err;  // refused: the edited scenario keeps its last valid value
      } else {
        edit_ = trial;
        field_errors_.erase(key);
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s, valid range %s %s", key.c_str(), f.range, f.unit);
    if (auto it = field_errors_.find(key); it != field_errors_.end()) {
      ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
      ImGui::TextWrapped("refused: %s", it->second.c_str());
      ImGui::PopStyleColor();
    }
    if (key == "targets.observation_duration_s") {
      int k = edit_.targets.candidates_per_window;
      ImGui::SetNextItemWidth(130.0f * ui_scale_);
      if (ImGui::InputInt("candidate times K##K", &k)) {
        Scenario trial = edit_;
        trial.targets.candidates_per_window = k;
        if (auto err = find_error_in_scenario(trial)) field_errors_["K"] = *err;
        else edit_ = trial, field_errors_.erase("K");
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("targets.candidates_per_window, valid range [1, 64]");
      if (auto it = field_errors_.find("K"); it != field_errors_.end())
        ImGui::TextColored(kErrorColour, "refused: %s", it->second.c_str());
    }
  }
  ImGui::TextDisabled("instance");
  ImGui::SetNextItemWidth(130.0f * ui_scale_);
  int n = n_edit_;
  if (ImGui::InputInt("targets N", &n)) {
    if (n < 1 || n > kStudioMaxTargets)
      field_errors_["N"] = "N = " + std::to_string(n) + " is outside [1, " + std::to_string(kStudioMaxTargets) + "]";
    else n_edit_ = n, field_errors_.erase("N");
  }
  if (auto it = field_errors_.find("N"); it != field_errors_.end()) ImGui::TextColored(kErrorColour, "refused: %s", it->second.c_str());
  ImGui::SetNextItemWidth(130.0f * ui_scale_);
  ImGui::InputScalar("seed", ImGuiDataType_U64, &seed_edit_);
  ImGui::BeginDisabled(!field_errors_.empty() || job_running());
  if (ImGui::Button("Regenerate")) guarded(*this, [&] { generate(); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Next seed")) {
    ++seed_edit_;
    if (field_errors_.empty() && !job_running()) guarded(*this, [&] { generate(); });
  }
  if (instance_) ImGui::TextDisabled("%s", instance_source_.c_str());

  char path[512];
  std::snprintf(path, sizeof path, "%s", path_edit_.c_str());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##path", "file path (or drop a file on the window)", path, sizeof path)) path_edit_ = path;
  ImGui::BeginDisabled(job_running());
  if (ImGui::Button("Load")) guarded(*this, [&] { load_file(path_edit_); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Save scenario")) guarded(*this, [&] {
      save_scenario(path_edit_);
      set_status("wrote " + path_edit_);
    });
  ImGui::SameLine();
  if (ImGui::Button("Save instance")) guarded(*this, [&] {
      save_instance(path_edit_);
      set_status("wrote " + path_edit_);
    });
  if (!settings_.recent_files.empty() && ImGui::TreeNode("recent files")) {
    for (const std::string& f : settings_.recent_files)
      if (ImGui::Selectable(f.c_str())) path_edit_ = f;
    ImGui::TreePop();
  }
  ImGui::PopID();
}

void Studio::panel_schedulers() {
  ImGui::PushID("schedulers");
  ImGui::SetNextItemWidth(100.0f * ui_scale_);
  ImGui::InputDouble("exact time limit (s)", &exact_time_limit_s_, 0.0, 0.0, "%.1f");
  exact_time_limit_s_ = std::clamp(exact_time_limit_s_, 0.01, 86400.0);
  // Model picker for dqn: the shipped models, or any path.
  const std::string shown = settings_.model_path.empty() ? "shipped default (" +
                                std::filesystem::path(default_model_path()).filename().string() + ")"
                                                          : settings_.model_path;
  ImGui::SetNextItemWidth(-90.0f * ui_scale_);
  if (ImGui::BeginCombo("dqn model", shown.c_str())) {
    if (ImGui::Selectable("shipped default", settings_.model_path.empty())) settings_.model_path.clear();
    for (const std::string& m : models_)
      if (ImGui::Selectable(m.c_str(), settings_.model_path == m)) settings_.model_path = m;
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(job_running() || !instance_);
  int col = 0;
  for (const std::string& a : scheduler_names()) {
    if (col++ % 3 != 0) ImGui::SameLine();
    if (ImGui::Button(("Run " + a).c_str())) guarded(*this, [&] { start_scheduler(a); });
  }
  ImGui::SameLine();
  if (ImGui::Button("Run all")) guarded(*this, [&] { run_all(); });
  ImGui::EndDisabled();
  if (!schedules_.empty() &&
      ImGui::BeginTable("results", 6, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* h : {"show", "algorithm", "profit", "precision", "discarded", "waste kJ"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const auto& [name, s] : schedules_) {
      const ScheduleMetrics m = compute_metrics(s);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool is_a = show_a_ == name;
      if (ImGui::RadioButton(("##a" + name).c_str(), is_a)) show_a_ = name, slots_dirty_ = true;
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name.c_str());
      if (s.report.upper_bound && !s.report.proven_optimal && ImGui::IsItemHovered())
        ImGui::SetTooltip("not proven optimal: %s\nupper bound %.3f", s.report.stopped.c_str(), *s.report.upper_bound);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", m.profit);
      ImGui::TableNextColumn();
      ImGui::Text("%.0f %% of %d", 100.0 * m.precision, m.n_scheduled);
      ImGui::TableNextColumn();
      ImGui::Text("%d", m.discarded);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", m.wasted_energy_j / 1000.0);
    }
    ImGui::EndTable();
  }
  ImGui::PopID();
}

void Studio::panel_evaluation() {
  ImGui::PushID("evaluate");
  ImGui::TextWrapped("The paper's grid for one case at the current N (%d): fresh evaluation instances, every "
                     "algorithm ticked, exact for the optimum.",
                     instance_ ? instance_->n_targets() : 0);
  ImGui::SetNextItemWidth(80.0f * ui_scale_);
  ImGui::SliderInt("case", &eval_case_, 1, 4);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100.0f * ui_scale_);
  ImGui::InputInt("instances", &eval_instances_);
  eval_instances_ = std::clamp(eval_instances_, 1, 1000);
  for (auto& [a, on] : eval_algos_) {
    ImGui::Checkbox(a.c_str(), &on);
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::BeginDisabled(job_running() || !instance_);
  if (ImGui::Button("Evaluate")) guarded(*this, [&] {
      std::vector<std::string> algos;
      for (const auto& [a, on] : eval_algos_)
        if (on) algos.push_back(a);
      start_evaluation(eval_case_, eval_instances_, algos);
    });
  ImGui::EndDisabled();
  if (eval_) {
    ImGui::Text("case %d, N = %d, %d instances, %.1f s", eval_->config.cases[0], eval_->config.sizes[0],
                eval_->config.instances, eval_->wall_s);
    if (ImGui::BeginTable("eval", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
      for (const char* h : {"algorithm", "profit", "% of optimum", "precision", "discarded"}) ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      for (const std::string& a : eval_->config.algos) {
        double p = 0, po = 0, pr = 0, d = 0;
        int k = 0, ko = 0;
        for (const EvalRow& r : eval_->rows) {
          if (r.algo != a) continue;
          p += r.metrics.profit, pr += r.metrics.precision, d += r.metrics.discarded, ++k;
          if (r.metrics.profit_pct_of_optimum) po += *r.metrics.profit_pct_of_optimum, ++ko;
        }
        if (k == 0) continue;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(a.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", p / k);
        ImGui::TableNextColumn();
        if (ko > 0) ImGui::Text("%.1f", po / ko);
        else ImGui::TextDisabled("-");
        ImGui::TableNextColumn();
        ImGui::Text("%.1f %%", 100.0 * pr / k);
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", d / k);
      }
      ImGui::EndTable();
    }
  }
  ImGui::PopID();
}

void Studio::panel_compare() {
  ImGui::PushID("compare");
  if (schedules_.size() < 2) {
    ImGui::TextDisabled("Run two schedulers to compare them.");
    ImGui::PopID();
    return;
  }
  auto pick = [&](const char* label, std::string& which) {
    ImGui::SetNextItemWidth(150.0f * ui_scale_);
    if (ImGui::BeginCombo(label, which.empty() ? "(none)" : which.c_str())) {
      for (const auto& [name, s] : schedules_)
        if (ImGui::Selectable(name.c_str(), which == name)) which = name, slots_dirty_ = true;
      ImGui::EndCombo();
    }
  };
  pick("A", show_a_);
  ImGui::SameLine();
  pick("B", show_b_);
  if (ImGui::Checkbox("side by side", &side_by_side_)) slots_dirty_ = true;
  const auto a = schedules_.find(show_a_), b = schedules_.find(show_b_);
  if (a == schedules_.end() || b == schedules_.end()) {
    ImGui::PopID();
    return;
  }
  const ScheduleMetrics ma = compute_metrics(a->second), mb = compute_metrics(b->second);
  if (ImGui::BeginTable("cmp", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* h : {"metric", "A", "B", "B - A"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    auto row = [](const char* name, double x, double y, const char* f) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      for (double v : {x, y, y - x}) {
        ImGui::TableNextColumn();
        ImGui::Text(f, v);
      }
    };
    row("profit", ma.profit, mb.profit, "%.3f");
    row("images", ma.n_scheduled, mb.n_scheduled, "%.0f");
    row("useful", ma.n_useful, mb.n_useful, "%.0f");
    row("precision %", 100.0 * ma.precision, 100.0 * mb.precision, "%.1f");
    row("discarded", ma.discarded, mb.discarded, "%.0f");
    row("slew s", ma.manoeuvre_s, mb.manoeuvre_s, "%.1f");
    row("energy waste kJ", ma.wasted_energy_j / 1000.0, mb.wasted_energy_j / 1000.0, "%.2f");
    ImGui::EndTable();
  }
  std::vector<int> in_a(static_cast<size_t>(instance_->n_targets()), 0), in_b(in_a.size(), 0);
  for (const Observation& o : a->second.observations) in_a[static_cast<size_t>(o.node.target)] = 1;
  for (const Observation& o : b->second.observations) in_b[static_cast<size_t>(o.node.target)] = 1;
  std::string only_a, only_b;
  for (size_t i = 0; i < in_a.size(); ++i) {
    if (in_a[i] && !in_b[i]) only_a += std::to_string(i) + " ";
    if (in_b[i] && !in_a[i]) only_b += std::to_string(i) + " ";
  }
  ImGui::TextWrapped("only in A: %s", only_a.empty() ? "-" : only_a.c_str());
  ImGui::TextWrapped("only in B: %s", only_b.empty() ? "-" : only_b.c_str());
  ImGui::PopID();
}

void Studio::panel_target() {
  if (!instance_ || view_.selected_target < 0) {
    ImGui::TextDisabled("Click a target on the map or the timeline.");
    return;
  }
  target_tooltip(view_.selected_target);
}

void Studio::target_tooltip(int i) {
  const Target& tg = instance_->targets[static_cast<size_t>(i)];
  ImGui::Text("target %d   %.3f, %.3f deg", i, tg.center.lat_deg, tg.center.lon_deg);
  ImGui::Text("window %.1f - %.1f s (%.1f s)", tg.window.start_s, tg.window.end_s, tg.window.duration_s());
  if (ImGui::BeginTable("nodes", 7, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* h : {"n", "t s", "GSD m", "cloud", "Cn2", "f", "profit"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const Node& n : instance_->nodes) {
      if (n.target != i) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", n.n);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", n.t_s);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", n.gsd_m);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", n.cloud_fraction);
      ImGui::TableNextColumn();
      ImGui::Text("%.1e", n.cn2);
      ImGui::TableNextColumn();
      ImGui::Text("%d", n.f);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", n.profit);
    }
    ImGui::EndTable();
  }
  for (const auto& [name, s] : schedules_)
    for (const Observation& o : s.observations)
      if (o.node.target == i)
        ImGui::Text("%s: captured at %.2f s, profit %.3f%s", name.c_str(), o.node.t_s, o.node.profit,
                    o.node.profit > 0 ? "" : " (discarded)");
}

void Studio::panel_export() {
  ImGui::PushID("export");
  auto path_row = [&](const char* id, std::string& p) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s", p.c_str());
    ImGui::SetNextItemWidth(-150.0f * ui_scale_);
    if (ImGui::InputText(id, buf, sizeof buf)) p = buf;
    ImGui::SameLine();
  };
  path_row("##json", export_json_);
  if (ImGui::Button("Schedule JSON")) guarded(*this, [&] {
      export_schedule_json(export_json_);
      set_status("wrote " + export_json_);
    });
  path_row("##csv", export_csv_);
  if (ImGui::Button("Schedule CSV")) guarded(*this, [&] {
      export_schedule_csv(export_csv_);
      set_status("wrote " + export_csv_);
    });
  path_row("##png", export_png_);
  if (ImGui::Button("Screenshot PNG")) request_screenshot(export_png_);
  path_row("##mp4", export_mp4_);
  ImGui::BeginDisabled(job_running());
  if (ImGui::Button("Video MP4")) guarded(*this, [&] { start_video_export(export_mp4_, video_); });
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(160.0f * ui_scale_);
  ImGui::InputDouble("from (s)##vf", &video_.from_s, 0, 0, "%.1f");
  ImGui::SetNextItemWidth(160.0f * ui_scale_);
  ImGui::InputDouble("to (s, 0 = end)##vt", &video_.to_s, 0, 0, "%.1f");
  ImGui::SetNextItemWidth(160.0f * ui_scale_);
  ImGui::InputDouble("speed (sim s per s)##vs", &video_.speed, 0, 0, "%.0f");
  static const char* kSizes[] = {"960x540", "1280x720", "1920x1080"};
  int size_k = video_.height == 540 ? 0 : video_.height == 1080 ? 2 : 1;
  ImGui::SetNextItemWidth(160.0f * ui_scale_);
  if (ImGui::Combo("size##vz", &size_k, kSizes, 3)) {
    const int hs[] = {540, 720, 1080};
    video_.height = hs[size_k];
    video_.width = video_.height * 16 / 9;
  }
  ImGui::TextDisabled("The video is rendered headless by aeos render; needs ffmpeg.");
  ImGui::PopID();
}

void Studio::transport_bar(float width) {
  ImGui::Begin("##transport", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground);
  if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
  ImGui::SameLine();
  if (ImGui::Button("|<")) set_time(0.0);
  ImGui::SameLine();
  if (ImGui::Button("< obs")) step_observation(-1);
  ImGui::SameLine();
  if (ImGui::Button("obs >")) step_observation(+1);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f * ui_scale_);
  float speed = static_cast<float>(speed_);
  if (ImGui::SliderFloat("speed x", &speed, 1.0f, 200.0f, "%.0f", ImGuiSliderFlags_Logarithmic)) speed_ = speed;
  ImGui::SameLine();
  bool follow = view_.follow_satellite;
  if (ImGui::Checkbox("follow satellite", &follow)) set_follow(follow);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f * ui_scale_);
  float zoom = static_cast<float>(view_.zoom);
  if (ImGui::SliderFloat("zoom", &zoom, 0.25f, 64.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) set_zoom(zoom);
  const double end = instance_ ? instance_->scenario.observation_period_s : 1.0;
  ImGui::SetNextItemWidth(width - 40.0f * ui_scale_);
  float t = static_cast<float>(t_s_);
  if (ImGui::SliderFloat("##t", &t, 0.0f, static_cast<float>(end), "t = %.1f s")) set_time(t);
  ImGui::End();
}

void Studio::keyboard() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  // ImGui 1.86 names only a few keys; the others are GLFW key codes, which equal the ASCII code of
  // printable keys (upper case for letters).
  constexpr int kKeyF = 'F', kKeyEqual = '=', kKeyMinus = '-', kKeyPadSubtract = 333, kKeyPadAdd = 334;
  auto named = [](ImGuiKey k) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(k)); };
  if (named(ImGuiKey_Space)) playing_ = !playing_;
  if (named(ImGuiKey_RightArrow)) step_observation(+1);
  if (named(ImGuiKey_LeftArrow)) step_observation(-1);
  if (named(ImGuiKey_Home)) set_time(0.0);
  if (named(ImGuiKey_End) && instance_) set_time(instance_->scenario.observation_period_s);
  if (ImGui::IsKeyPressed(kKeyEqual) || ImGui::IsKeyPressed(kKeyPadAdd)) set_zoom(view_.zoom * 1.25);
  if (ImGui::IsKeyPressed(kKeyMinus) || ImGui::IsKeyPressed(kKeyPadSubtract)) set_zoom(view_.zoom / 1.25);
  if (ImGui::IsKeyPressed(kKeyF, false)) set_follow(!view_.follow_satellite);
  if (named(ImGuiKey_Escape)) view_.selected_target = -1;
}

}  // namespace aeos::studio
