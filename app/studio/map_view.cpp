// The map area: one or two scenes (side by side in compare mode) drawn by render/'s SceneRenderer
// into textures and shown as images, with the mouse handling that turns pixels back into targets,
// ground kilometres and times through the renderer's own geometry (never a second copy of it).
// Also the video export, which runs the headless `aeos render` beside this executable.
#include <imgui.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "app/studio/studio.hpp"
#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/schedule/schedule_json.hpp"
#include "core/schedule/schedulers.hpp"
#include "render/canvas.hpp"

extern char** environ;

namespace aeos::studio {

void Studio::rebuild_slots(int width, int height) {
  slots_.clear();
  slot_w_ = width;
  slot_h_ = height;
  slots_dirty_ = false;
  if (!instance_) return;
  std::vector<std::string> names{show_a_};
  if (side_by_side_ && !show_b_.empty() && schedules_.count(show_b_)) names.push_back(show_b_);
  static const Schedule kNone{"(no schedule yet)", {}, {}};
  for (const std::string& name : names) {
    auto slot = std::make_unique<SceneSlot>();
    slot->algo = name;
    const auto it = schedules_.find(name);
    const Schedule& s = it == schedules_.end() ? kNone : it->second;
    render::SceneOptions opt;
    opt.title = instance_->scenario.name + ", N = " + std::to_string(instance_->n_targets()) + ", seed " +
                std::to_string(instance_->seed);
    slot->scene = std::make_unique<render::Scene>(*instance_, s, opt);
    slot->canvas = std::make_unique<render::Canvas>(width, height);
    slot->renderer = std::make_unique<render::SceneRenderer>(*slot->canvas, *slot->scene, 0.0,
                                                             instance_->scenario.observation_period_s);
    slot->width = width;
    slot->height = height;
    slots_.push_back(std::move(slot));
  }
}

void Studio::map_area(float x, float y, float w, float h, float fb_scale) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##map", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  const int count = side_by_side_ && !show_b_.empty() && schedules_.count(show_b_) ? 2 : 1;
  const float cell_w = std::floor(w / static_cast<float>(count));
  // Scenes are drawn at the framebuffer's resolution, in even sizes (so a video of them encodes).
  const int pw = std::max(64, static_cast<int>(cell_w * fb_scale) & ~1), ph = std::max(64, static_cast<int>(h * fb_scale) & ~1);
  const bool resizing = ImGui::IsMouseDown(0) && (pw != slot_w_ || ph != slot_h_) && !slots_.empty();
  if ((slots_dirty_ || pw != slot_w_ || ph != slot_h_ || static_cast<int>(slots_.size()) != count) && !resizing)
    rebuild_slots(pw, ph);
  for (size_t k = 0; k < slots_.size(); ++k) {
    SceneSlot& slot = *slots_[k];
    slot.x0 = x + static_cast<float>(k) * cell_w;
    slot.y0 = y;
    slot.px0 = static_cast<int>(std::lround(slot.x0 * fb_scale));
    slot.py0 = static_cast<int>(std::lround(slot.y0 * fb_scale));
    // The scene itself is drawn by draw_scenes() under the UI; here only its place and the mouse.
    ImGui::SetCursorScreenPos(ImVec2(slot.x0, slot.y0));
    ImGui::Dummy(ImVec2(static_cast<float>(slot.width) / fb_scale, static_cast<float>(slot.height) / fb_scale));
    handle_map_input(slot, fb_scale);
  }
  if (slots_.empty()) ImGui::TextDisabled("No instance: generate or load one.");
  ImGui::End();
}

void Studio::draw_scenes(int fb_width, int fb_height) const {
  ImGuiContext* ui = ImGui::GetCurrentContext();
  for (const auto& slot : slots_)
    slot->renderer->render_at(slot->px0, slot->py0, fb_width, fb_height, t_s_, view_);  // its own ImGui context
  ImGui::SetCurrentContext(ui);
}

void Studio::handle_map_input(SceneSlot& slot, float fb_scale) {
  ImGuiIO& io = ImGui::GetIO();
  const render::SceneRenderer& r = *slot.renderer;
  const render::SceneLayout& L = r.layout();
  const render::Px p{(io.MousePos.x - slot.x0) * fb_scale, (io.MousePos.y - slot.y0) * fb_scale};
  const bool hovered = ImGui::IsItemHovered();
  const int hit = hovered ? r.target_at(p, t_s_, view_) : -1;
  view_.hovered_target = script_hover_ >= 0 ? script_hover_ : hit;
  // The tooltip of the target under the mouse (or the one a script hovers, shown beside it).
  if (view_.hovered_target >= 0 && !scrubbing_ && !dragging_map_ && (hit >= 0 || (script_hover_ >= 0 && &slot == slots_.front().get()))) {
    if (hit < 0) {
      const render::StripView v = r.zoom_view(t_s_, view_);
      const render::Px c = v.to_px(render::strip_km_of(instance_->weather.frame,
                                                       instance_->targets[static_cast<size_t>(view_.hovered_target)].center));
      ImGui::SetNextWindowPos(ImVec2(slot.x0 + c.x / fb_scale + 24.0f, slot.y0 + c.y / fb_scale + 12.0f));
    }
    ImGui::BeginTooltip();
    target_tooltip(view_.hovered_target);
    ImGui::EndTooltip();
  }
  if (hovered && ImGui::IsMouseClicked(0)) {
    if (L.timeline.contains(p)) {
      scrubbing_ = true;
      if (hit >= 0) view_.selected_target = hit;
    } else if (L.zoom.contains(p)) {
      dragging_map_ = true;
    } else if (L.world.contains(p)) {
      view_.selected_target = hit;
    }
  }
  if (scrubbing_) {
    if (ImGui::IsMouseDown(0)) set_time(r.timeline_t_at(p.x, t_s_, view_));
    else scrubbing_ = false;
  }
  if (dragging_map_) {
    const ImVec2 drag = ImGui::GetMouseDragDelta(0, 3.0f);
    if (ImGui::IsMouseDown(0)) {
      if (drag.x != 0.0f || drag.y != 0.0f) {
        if (view_.follow_satellite) set_follow(false);
        const double kpp = r.zoom_view(t_s_, view_).km_per_px;
        view_.center.cross += io.MouseDelta.x * fb_scale * kpp;
        view_.center.along += io.MouseDelta.y * fb_scale * kpp;
      }
    } else {
      if (drag.x == 0.0f && drag.y == 0.0f) view_.selected_target = hit;  // a click, not a drag
      dragging_map_ = false;
    }
  }
  if (!hovered) return;
  const double factor = std::pow(1.2, static_cast<double>(io.MouseWheel));
  if (L.zoom.contains(p) && io.MouseWheel != 0.0f) {
    const render::StripView v = r.zoom_view(t_s_, view_);
    const render::StripKm at = v.from_px(p);
    const double z0 = view_.zoom;
    set_zoom(view_.zoom * factor);
    const double f = view_.zoom / z0;
    if (!view_.follow_satellite) {  // keep the ground point under the mouse in place
      view_.center.along = at.along - (at.along - view_.center.along) / f;
      view_.center.cross = at.cross - (at.cross - view_.center.cross) / f;
    }
  }
  if (L.timeline.contains(p)) {
    const auto [a, z] = r.timeline_span(t_s_, view_);
    const double period = instance_->scenario.observation_period_s;
    auto set_span = [&](double t0, double t1) {
      const double span = std::clamp(t1 - t0, 5.0, period);
      t0 = std::clamp(t0, 0.0, period - span);
      view_.timeline_t0_s = t0;
      view_.timeline_t1_s = t0 + span;
    };
    if (io.MouseWheel != 0.0f) {
      const double tm = r.timeline_t_at(p.x, t_s_, view_);
      set_span(tm - (tm - a) / factor, tm + (z - tm) / factor);
    }
    if (ImGui::IsMouseDragging(1)) {
      const double px_span = r.timeline_x(z, t_s_, view_) - r.timeline_x(a, t_s_, view_);
      const double dt = -static_cast<double>(io.MouseDelta.x * fb_scale) / px_span * (z - a);
      set_span(a + dt, z + dt);
    }
    if (ImGui::IsMouseDoubleClicked(0)) view_.timeline_t0_s = view_.timeline_t1_s = 0.0;
  }
}

// [SECTION] video export ----------------------------------------------------------------------

namespace {

std::string self_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

// The last "k/n" of the CLI's progress bar in its log, as a fraction.
double progress_in_log(const std::string& log) {
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  static const std::regex kFrames(R"((\d+)/(\d+) frames)");
  double best = -1.0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kFrames); it != std::sregex_iterator(); ++it) {
    const double k = std::stod((*it)[1]), n = std::stod((*it)[2]);
    if (n > 0) best = k / n;
  }
  return best;
}

}  // namespace

void Studio::start_video_export(const std::string& mp4_path, const VideoOptions& o) {
  if (!(o.speed > 0.0 && o.speed <= 10000.0)) throw InputError("video speed must be in (0, 10000] simulated s per s");
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320 || o.width % 2 || o.height % 2)
    throw InputError("video size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " must be even and within 16x16 .. 7680x4320");
  const auto it = schedules_.find(show_a_);
  if (it == schedules_.end()) throw InputError("no schedule shown: run a scheduler first");
  if (job_) throw InputError("a job is running; wait for it or cancel it first");
  const std::string aeos = self_dir() + "/aeos";
  if (access(aeos.c_str(), X_OK) != 0)
    throw InputError(aeos + ": the headless aeos tool is not beside the studio (build the target aeos)");
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / ("aeos-studio-" + std::to_string(getpid()) + "-video");
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  const std::string inst = (tmp / "instance.json").string(), sched = (tmp / "schedule.json").string(),
                    log = (tmp / "render.log").string(), frames = (tmp / "frames").string();
  write_file_atomic(inst, instance_to_text(*instance_));
  write_file_atomic(sched, schedule_to_json(*instance_, it->second, compute_metrics(it->second)).dump(2) + "\n");
  std::vector<std::string> args{aeos,     "render", inst, "--schedule", sched, "--mp4", mp4_path, "--size",
                                std::to_string(o.width) + "x" + std::to_string(o.height), "--speed",
                                std::to_string(o.speed)};
  if (o.to_s > o.from_s) {
    args.insert(args.end(), {"--from", std::to_string(o.from_s), "--to", std::to_string(o.to_s)});
  }
  job_kind_ = "video";
  job_ = std::make_unique<Job>("video", [args, log, tmp, mp4_path](Job::Control& c) {
    c.set_status("rendering " + mp4_path);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw OutputError(args[0] + ": cannot start (" + std::strerror(rc) + ")");
    int status = 0;
    while (true) {
      const pid_t w = waitpid(pid, &status, WNOHANG);
      if (w == pid) break;
      if (c.cancel.load()) {
        kill(pid, SIGTERM);
        waitpid(pid, &status, 0);
        std::filesystem::remove_all(tmp);
        throw Cancelled();
      }
      c.progress = progress_in_log(log);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    std::string tail;
    {
      std::ifstream in(log);
      std::string line;
      while (std::getline(in, line))
        if (!line.empty()) tail = line;
    }
    std::filesystem::remove_all(tmp);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw OutputError("aeos render failed: " + tail);
    c.progress = 1.0;
    return "wrote " + mp4_path;
  });
}

}  // namespace aeos::studio
