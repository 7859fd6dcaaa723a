// The studio's state and its UI: a scenario being edited, the instance drawn from it, the schedules
// run on it, and the view (time, pan, zoom, selection). One frame() call builds the ImGui panels
// and draws the scene(s) with render/'s SceneRenderer into textures shown in the map area, so the
// window shows exactly the pictures of the headless frames. No GLFW here: main.cpp owns the window.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "app/studio/job.hpp"
#include "app/studio/settings.hpp"
#include "core/eval/evaluation.hpp"
#include "core/scenario/instance.hpp"
#include "core/schedule/graph.hpp"
#include "core/schedule/metrics.hpp"
#include "core/schedule/schedule.hpp"
#include "render/scene.hpp"

namespace aeos::render {
class Canvas;
}  // namespace aeos::render

namespace aeos::studio {

/// One schedule shown in the map area: its scene and the GL objects that draw it.
struct SceneSlot {
  std::string algo;
  std::unique_ptr<render::Scene> scene;
  std::unique_ptr<render::Canvas> canvas;
  std::unique_ptr<render::SceneRenderer> renderer;
  float x0 = 0, y0 = 0;      ///< where it sits in the window (ImGui coordinates)
  int px0 = 0, py0 = 0;      ///< the same in framebuffer pixels
  int width = 0, height = 0;  ///< framebuffer pixels
  ~SceneSlot();
};

struct EvalResult {
  EvalConfig config;
  std::vector<EvalRow> rows;
  double wall_s = 0.0;
};

class Studio {
 public:
  Studio(Settings& settings, std::string settings_path);
  ~Studio();

  // Actions (from the panels, the keyboard or a script). Each throws InputError/OutputError with a
  // sentence for the user; the panels show it in the status line.
  /// A scenario file ("aeos-scenario/1") becomes the edited scenario and is generated; an instance
  /// file ("aeos-instance/1") is shown as it is. Anything else is refused.
  void load_file(const std::string& path);
  void save_scenario(const std::string& path) const;
  void save_instance(const std::string& path) const;
  /// Draws the instance of the edited scenario, N and seed (refused while a field is invalid).
  void generate();
  /// Starts a scheduler in the background (one job at a time).
  void start_scheduler(const std::string& algo);
  /// Runs every scheduler, one after another in the background.
  void run_all();
  /// Starts an evaluation of the paper's case on `instances` instances of the current N.
  void start_evaluation(int case_id, int instances, const std::vector<std::string>& algos);
  /// Video of the shown schedule over [from, to] (to <= from: the whole pass), rendered by the
  /// headless `aeos render` beside this executable.
  struct VideoOptions {
    double from_s = 0.0, to_s = 0.0;
    double speed = 50.0;  ///< simulated seconds per video second
    int width = 1280, height = 720;
  };
  void start_video_export(const std::string& mp4_path, const VideoOptions& o);
  /// A job is running or waiting to be taken (its result is not in yet), or "Run all" has more.
  bool job_running() const { return job_ != nullptr || !run_queue_.empty(); }
  /// Waits for the job to finish (scripts); takes its result.
  void wait_for_job();
  void cancel_job();

  void set_time(double t_s);
  void step_observation(int direction);  ///< -1 previous, +1 next observation of schedule A
  void set_playing(bool p) { playing_ = p; }
  void set_speed(double s) { speed_ = s; }
  void set_zoom(double z);
  void set_follow(bool f);
  void select_target(int i);
  /// Time span of the timeline (t1 <= t0: the whole period).
  void set_timeline(double t0_s, double t1_s);
  /// N and seed for the next generate(); negative values keep the current ones.
  void set_generate_params(int n, long long seed);
  void hover_target(int i) { script_hover_ = i; }
  /// Shows schedule `a` (and `b` beside it when both are given and side_by_side).
  void show(const std::string& a, const std::string& b, bool side_by_side);
  void export_schedule_json(const std::string& path) const;
  void export_schedule_csv(const std::string& path) const;

  /// One UI frame: advance time by dt, poll the job, build the panels and place the scene(s). Call
  /// between ImGui::NewFrame() and ImGui::Render(); fb_scale is framebuffer pixels per window unit.
  void frame(double dt_s, float fb_scale);
  /// Draws the scene(s) straight into the window's framebuffer where frame() placed them: after
  /// the window is cleared, before the UI's draw data (which has no background there) goes on top.
  /// Restores the UI's ImGui context.
  void draw_scenes(int fb_width, int fb_height) const;
  /// Requests a screenshot of the next finished frame (main.cpp reads the back buffer).
  void request_screenshot(const std::string& path) { screenshot_path_ = path; }
  std::string take_screenshot_request() { return std::exchange(screenshot_path_, std::string()); }

  bool has_instance() const { return instance_ != nullptr; }
  const Instance* instance() const { return instance_.get(); }
  const std::map<std::string, Schedule>& schedules() const { return schedules_; }
  double time_s() const { return t_s_; }
  int selected_target() const { return view_.selected_target; }
  const std::string& status_line() const { return status_; }
  bool status_is_error() const { return status_error_; }
  bool quit_requested() const { return quit_; }
  void set_status(std::string s, bool error = false);
  void set_ui_scale(float s) { ui_scale_ = s; }
  /// Brings a panel tab to the front: scenario, run, compare, evaluate, export, help.
  void show_panel(const std::string& id);

 private:
  void set_instance(std::unique_ptr<Instance> inst, std::string source);
  void rebuild_slots(int width, int height);
  void take_job_result();
  const Schedule* schedule_a() const;

  void panel_left(float width, float height);
  void panel_scenario();
  void panel_schedulers();
  void panel_evaluation();
  void panel_compare();
  void panel_target();
  void panel_export();
  void transport_bar(float width);
  void map_area(float x, float y, float w, float h, float fb_scale);
  void handle_map_input(SceneSlot& slot, float fb_scale);
  void target_tooltip(int target);
  void keyboard();

  Settings& settings_;
  std::string settings_path_;

  // Scenario being edited.
  Scenario edit_;
  int n_edit_ = 100;
  unsigned long long seed_edit_ = 1;
  std::map<std::string, std::string> field_errors_;  ///< key -> reason, for values refused
  std::string path_edit_;                            ///< the file path box

  std::unique_ptr<Instance> instance_;
  std::unique_ptr<SchedulingGraph> graph_;
  std::string instance_source_;
  std::map<std::string, Schedule> schedules_;
  std::string show_a_, show_b_;
  bool side_by_side_ = false;
  std::vector<std::unique_ptr<SceneSlot>> slots_;
  bool slots_dirty_ = true;
  int slot_w_ = 0, slot_h_ = 0;

  // Scheduler options.
  double exact_time_limit_s_ = 60.0;
  std::vector<std::string> models_;  ///< model files found in assets/models
  std::unique_ptr<Job> job_;
  std::vector<std::string> run_queue_;  ///< schedulers still to run after the current job ("Run all")
  std::string job_kind_;  ///< "schedule:<algo>", "evaluate", "video"
  std::shared_ptr<Schedule> job_schedule_;
  std::shared_ptr<EvalResult> job_eval_;
  std::optional<EvalResult> eval_;
  int eval_case_ = 1, eval_instances_ = 20;
  std::map<std::string, bool> eval_algos_;

  // View.
  double t_s_ = 0.0;
  bool playing_ = false;
  double speed_ = 20.0;  ///< simulated seconds per second
  render::FrameView view_;
  int script_hover_ = -1;
  bool dragging_map_ = false, scrubbing_ = false;

  // Export paths.
  std::string export_json_ = "schedule.json", export_csv_ = "schedule.csv", export_png_ = "studio.png",
              export_mp4_ = "schedule.mp4";
  std::string screenshot_path_;
  VideoOptions video_;

  std::string status_;
  bool status_error_ = false;
  bool quit_ = false;
  float ui_scale_ = 1.0f;
  std::string forced_panel_;
};

}  // namespace aeos::studio
