// aeos-studio: the interactive studio. Owns the GLFW window and the UI's ImGui context, runs the
// optional script, takes screenshots and logs frame times; everything else is in Studio.
//
//   aeos-studio [scenario.json | instance.json] [--script steps.json] [--screenshot out.png] [--exit]
//               [--size 1600x900] [--settings FILE | --no-settings] [--frame-log FILE]
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <numeric>

#include "app/studio/script.hpp"
#include "app/studio/studio.hpp"
#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/learn/dqn.hpp"
#include "render/assets.hpp"
#include "render/frame_writer.hpp"
#include "render/gl/gl_api.hpp"
#include "render/gl/gl_api_load.hpp"
#include "render/readback.hpp"

namespace {

using namespace aeos;
using namespace aeos::studio;

std::vector<std::string> g_dropped;  // files dropped on the window, taken by the next frame

struct FrameStats {
  std::vector<double> ms;
  std::string summary() const {
    if (ms.empty()) return "no frames measured";
    std::vector<double> v = ms;
    std::sort(v.begin(), v.end());
    auto q = [&](double f) { return v[std::min(v.size() - 1, static_cast<size_t>(f * static_cast<double>(v.size())))]; };
    char buf[256];
    std::snprintf(buf, sizeof buf, "%zu frames: median %.2f ms, p95 %.2f ms, max %.2f ms, mean %.2f ms", v.size(), q(0.5),
                  q(0.95), v.back(), std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()));
    return buf;
  }
};

// Runs script steps between frames. A step that waits (a job, a frame count) holds the script.
class ScriptRunner {
 public:
  ScriptRunner(std::vector<ScriptStep> steps, Studio& st, GLFWwindow* w) : steps_(std::move(steps)), st_(st), win_(w) {}
  bool done() const { return next_ >= steps_.size() && wait_frames_ == 0 && !waiting_job_ && !measuring_; }
  bool measuring() const { return measuring_; }
  FrameStats& stats() { return stats_; }
  const std::string& measure_summary() const { return measure_summary_; }

  /// Called once per frame before the UI is built. Throws InputError/OutputError on a failed step.
  void before_frame() {
    if (waiting_job_) {
      if (st_.job_running()) {
        if (st_.status_is_error()) throw InputError(current_ + ": " + st_.status_line());
        return;
      }
      waiting_job_ = false;
      st_.wait_for_job();  // takes the result
      if (st_.status_is_error()) throw InputError(current_ + ": " + st_.status_line());
    }
    if (wait_frames_ > 0) {
      --wait_frames_;
      if (wait_frames_ == 0 && measuring_) {
        measuring_ = false;
        st_.set_playing(false);
        measure_summary_ = stats_.summary();
        std::printf("aeos-studio: frame time over %s\n", measure_summary_.c_str());
      }
      if (wait_frames_ > 0) return;
      st_.set_playing(false);
    }
    while (next_ < steps_.size() && wait_frames_ == 0 && !waiting_job_) run(steps_[next_++]);
  }

 private:
  void run(const ScriptStep& s) {
    current_ = s.where + " '" + s.op + "'";
    const Json& a = s.arg;
    if (s.op == "load") {
      st_.load_file(a.get<std::string>());
    } else if (s.op == "generate") {
      st_.set_generate_params(a.value("n", -1), a.value("seed", -1LL));
      st_.generate();
    } else if (s.op == "run") {
      st_.start_scheduler(a.get<std::string>());
      waiting_job_ = true;
    } else if (s.op == "run_all") {
      if (a.get<bool>()) st_.run_all();
      waiting_job_ = true;
    } else if (s.op == "evaluate") {
      std::vector<std::string> algos;
      for (const auto& x : a["algos"]) algos.push_back(x.get<std::string>());
      st_.start_evaluation(a.value("case", 1), a.value("instances", 5), algos);
      waiting_job_ = true;
    } else if (s.op == "export_video") {
      Studio::VideoOptions o;
      std::string path;
      if (a.is_string()) {
        path = a.get<std::string>();
      } else {
        path = a["path"].get<std::string>();
        o.from_s = a.value("from", 0.0);
        o.to_s = a.value("to", 0.0);
        o.speed = a.value("speed", 50.0);
        o.width = a.value("width", 1280);
        o.height = a.value("height", 720);
      }
      st_.start_video_export(path, o);
      waiting_job_ = true;
    } else if (s.op == "show") {
      st_.show(a["a"].get<std::string>(), a.value("b", std::string()), a.value("side_by_side", false));
    } else if (s.op == "panel") {
      st_.show_panel(a.get<std::string>());
    } else if (s.op == "time") {
      st_.set_time(a.get<double>());
    } else if (s.op == "select") {
      st_.select_target(a.get<int>());
    } else if (s.op == "hover") {
      st_.hover_target(a.get<int>());
    } else if (s.op == "zoom") {
      st_.set_zoom(a.get<double>());
    } else if (s.op == "follow") {
      st_.set_follow(a.get<bool>());
    } else if (s.op == "timeline") {
      st_.set_timeline(a[0].get<double>(), a[1].get<double>());
    } else if (s.op == "mouse") {
      glfwSetCursorPos(win_, a[0].get<double>(), a[1].get<double>());
      wait_frames_ = 2;
    } else if (s.op == "frames") {
      wait_frames_ = std::max(1, a.get<int>());
    } else if (s.op == "play" || s.op == "measure") {
      if (a.contains("speed")) st_.set_speed(a["speed"].get<double>());
      st_.set_playing(true);
      wait_frames_ = a["frames"].get<int>();
      if (s.op == "measure") measuring_ = true, stats_.ms.clear();
    } else if (s.op == "export_json") {
      st_.export_schedule_json(a.get<std::string>());
    } else if (s.op == "save_instance") {
      st_.save_instance(a.get<std::string>());
    } else if (s.op == "export_csv") {
      st_.export_schedule_csv(a.get<std::string>());
    } else if (s.op == "screenshot") {
      st_.request_screenshot(a.get<std::string>());
      wait_frames_ = 1;
    }
  }

  std::vector<ScriptStep> steps_;
  Studio& st_;
  GLFWwindow* win_;
  size_t next_ = 0;
  int wait_frames_ = 0;
  bool waiting_job_ = false, measuring_ = false;
  std::string current_, measure_summary_;
  FrameStats stats_;
};

void write_window_png(const std::string& path, int w, int h) {
  render::Image img;
  img.width = w;
  img.height = h;
  img.rgba = render::read_framebuffer_rgba(w, h);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // the window is opaque
  render::write_png(path, img);
}

int run(int argc, char** argv) {
  CLI::App app{"AEOS Studio: explore scenarios, run the schedulers and compare them"};
  std::string file, script_path, screenshot, size = "", settings_file, frame_log;
  bool exit_after = false, no_settings = false;
  app.add_option("file", file, "Scenario or instance JSON to open");
  app.add_option("--script", script_path, "Run these steps (aeos-studio-script/1) after start");
  app.add_option("--screenshot", screenshot, "Save a PNG of the window when the script has run");
  app.add_flag("--exit", exit_after, "Quit when the script has run (and the screenshot is saved)");
  app.add_option("--size", size, "Window size WIDTHxHEIGHT (default: remembered, else 1600x900)");
  app.add_option("--settings", settings_file, "Settings file (default: ~/.config/aeos-studio/settings.json)");
  app.add_flag("--no-settings", no_settings, "Neither read nor write the settings file");
  app.add_option("--frame-log", frame_log, "Write the script's frame-time measurement to this file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // Scripted runs leave the user's settings alone unless a file is named.
  std::string settings_path = no_settings ? "" : !settings_file.empty() ? settings_file
                                                 : script_path.empty()  ? default_settings_path()
                                                                        : "";
  std::string warning;
  Settings settings = load_settings(settings_path, &warning);
  if (!warning.empty()) std::cerr << "aeos-studio: warning: " << warning << "\n";
  if (!size.empty()) {
    int w = 0, h = 0;
    char x = 0;
    if (std::sscanf(size.c_str(), "%d%c%d", &w, &x, &h) != 3 || x != 'x' || w < 320 || h < 240 || w > 16384 || h > 16384)
      throw InputError("--size " + size + ": expected WIDTHxHEIGHT, at least 320x240");
    settings.window_width = w;
    settings.window_height = h;
  }
  std::vector<ScriptStep> steps;
  if (!script_path.empty()) steps = load_script(script_path);

  register_dqn_scheduler();
  Studio studio(settings, settings_path);
  if (!file.empty()) studio.load_file(file);  // a bad file is refused before any window opens

  glfwSetErrorCallback([](int code, const char* msg) { std::cerr << "aeos-studio: GLFW error " << code << ": " << msg << "\n"; });
  if (!glfwInit()) throw OutputError("cannot start GLFW (no display? under CI run it with xvfb-run -a)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(settings.window_width, settings.window_height, "AEOS Studio", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    throw OutputError("cannot open an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(script_path.empty() ? 1 : 0);  // scripts run as fast as they can
  if (const std::string missing = render::load_gl_functions(glfwGetProcAddress); !missing.empty())
    throw OutputError("the OpenGL context lacks " + missing);
  glfwSetDropCallback(window, [](GLFWwindow*, int n, const char** paths) {
    for (int i = 0; i < n; ++i) g_dropped.emplace_back(paths[i]);
  });

  float content_scale = 1.0f, unused = 1.0f;
  glfwGetWindowContentScale(window, &content_scale, &unused);
  const float ui_scale = settings.ui_scale > 0.0f ? settings.ui_scale : std::max(1.0f, content_scale);
  IMGUI_CHECKVERSION();
  ImGuiContext* ui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; what is remembered lives in the settings file
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;
  const std::string_view ttf = render::font_ttf();
  io.Fonts->AddFontFromMemoryTTF(const_cast<char*>(ttf.data()), static_cast<int>(ttf.size()), 15.0f * ui_scale, &cfg);
  ImGui::StyleColorsDark();
  ImGui::GetStyle().ScaleAllSizes(ui_scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  studio.set_ui_scale(ui_scale);

  ScriptRunner runner(std::move(steps), studio, window);
  int exit_code = 0;
  int settle = 0;  // frames drawn since the script finished
  double last = glfwGetTime();
  while (!glfwWindowShouldClose(window)) {
    const auto t_frame = std::chrono::steady_clock::now();
    glfwPollEvents();
    ImGui::SetCurrentContext(ui);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const double now = glfwGetTime();
    // Scripts advance time by a fixed 1/60 s per frame, so their pictures do not depend on speed.
    const double dt = script_path.empty() ? std::min(0.1, now - last) : 1.0 / 60.0;
    last = now;
    for (const std::string& f : std::exchange(g_dropped, {})) {
      try {
        studio.load_file(f);
      } catch (const std::exception& e) {
        studio.set_status(e.what(), true);
      }
    }
    if (!script_path.empty()) {
      try {
        runner.before_frame();
      } catch (const std::exception& e) {
        std::cerr << "aeos-studio: error: " << e.what() << "\n";
        exit_code = 2;
        break;
      }
    }
    int fbw = 0, fbh = 0, ww = 0, wh = 0;
    glfwGetFramebufferSize(window, &fbw, &fbh);
    glfwGetWindowSize(window, &ww, &wh);
    const float fb_scale = ww > 0 ? static_cast<float>(fbw) / static_cast<float>(ww) : 1.0f;
    studio.frame(dt, fb_scale);
    ImGui::Render();
    glViewport(0, 0, fbw, fbh);
    glClearColor(0.06f, 0.07f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    studio.draw_scenes(fbw, fbh);
    glViewport(0, 0, fbw, fbh);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const bool script_done = !script_path.empty() && runner.done();
    std::string shot = studio.take_screenshot_request();
    if (shot.empty() && script_done && !screenshot.empty() && settle == 2) shot = screenshot;
    if (!shot.empty()) {
      try {
        write_window_png(shot, fbw, fbh);
        studio.set_status("wrote " + shot);
      } catch (const std::exception& e) {
        studio.set_status(e.what(), true);
        if (!script_path.empty()) {
          std::cerr << "aeos-studio: error: " << e.what() << "\n";
          exit_code = 2;
          break;
        }
      }
    }
    glfwSwapBuffers(window);
    if (runner.measuring()) {
      glFinish();
      runner.stats().ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_frame).count());
    }
    if (script_done) ++settle;
    if (script_done && exit_after && settle > 2) break;
  }
  if (!frame_log.empty() && !runner.measure_summary().empty())
    write_file_atomic(frame_log, "frame time over " + runner.measure_summary() + "\n");
  glfwGetWindowSize(window, &settings.window_width, &settings.window_height);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ui);
  glfwDestroyWindow(window);
  glfwTerminate();
  if (!settings_path.empty()) {
    try {
      save_settings(settings_path, settings);
    } catch (const std::exception& e) {
      std::cerr << "aeos-studio: warning: " << e.what() << "\n";
    }
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const aeos::InputError& e) {
    std::cerr << "aeos-studio: error: " << e.what() << "\n";
    return 2;
  } catch (const aeos::OutputError& e) {
    std::cerr << "aeos-studio: error: " << e.what() << "\n";
    return 2;
  }
}
