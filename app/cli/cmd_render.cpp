// aeos render: frames of a schedule on its instance, headless (OSMesa or EGL): a numbered PNG
// sequence and/or an H.264 MP4 through ffmpeg, or one still frame.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.hpp"
#include "app/cli/validators.hpp"
#include "app/cli/progress.hpp"
#include "core/io/errors.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/schedule/schedule_json.hpp"
#include "render/frame_writer.hpp"
#include "render/video.hpp"

namespace aeos::cli {

namespace {

void parse_size(const std::string& s, int* w, int* h) {
  int a = 0, b = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X'))
    throw InputError("--size '" + s + "': expected WIDTHxHEIGHT, e.g. 1280x720");
  *w = a;
  *h = b;
}

std::string scene_title(const Instance& inst) {
  return inst.scenario.name + " scenario, N = " + std::to_string(inst.n_targets()) + ", seed " + std::to_string(inst.seed);
}

}  // namespace

Runner add_render(CLI::App& app) {
  struct Options {
    std::string instance, schedule, out, mp4, size = "1280x720", gl = "osmesa";
    int fps = 30;
    double speed = 50.0, from = 0.0, slew_power_w = 100.0;
    std::optional<double> to, still;
    bool dry_run = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("render", "Render a schedule headless: PNG frames, an MP4, or one still");
  sub->add_option("instance", opt->instance, "Instance JSON file")->required();
  sub->add_option("--schedule", opt->schedule, "Schedule JSON file (of this instance)")->required();
  sub->add_option("--out", opt->out, "Folder for frame-000000.png ... (or still.png with --still)");
  sub->add_option("--mp4", opt->mp4, "Also write an H.264 MP4 (needs ffmpeg on the PATH)");
  sub->add_option("--size", opt->size, "Frame size WIDTHxHEIGHT")->default_val("1280x720");
  sub->add_option("--fps", opt->fps, "Frames per video second")->default_val(30);
  sub->add_option("--speed", opt->speed, "Simulated seconds per video second")->default_val(50.0)->check(finite_positive());
  sub->add_option("--from", opt->from, "Start time, s")->default_val(0.0)->check(finite_number());
  sub->add_option("--to", opt->to, "End time, s (default: the observation period)")->check(finite_number());
  sub->add_option("--still", opt->still, "Write one frame at this time instead of a sequence")->check(finite_number());
  sub->add_flag("--dry-run", opt->dry_run, "Draw and read back every frame but write nothing (measures the renderer)");
  sub->add_option("--gl", opt->gl, "Offscreen OpenGL: osmesa (default) or egl")->default_val("osmesa");
  sub->add_option("--slew-power", opt->slew_power_w, "Power drawn while slewing, W (energy metric)")
      ->default_val(100.0)
      ->check(finite_positive());
  return [opt] {
    render::VideoJob job;
    parse_size(opt->size, &job.width, &job.height);
    job.gl = render::parse_gl_provider(opt->gl);
    const Instance inst = load_instance_file(opt->instance);
    const Schedule sched = load_schedule_file(opt->schedule, inst);
    const render::Scene scene(inst, sched, {opt->slew_power_w, sched.algorithm + " - " + scene_title(inst)});
    if (opt->still) {
      if (opt->out.empty()) throw InputError("--still needs --out DIR");
      if (!opt->mp4.empty()) throw InputError("--still writes one PNG; leave out --mp4");
      if (!std::isfinite(*opt->still)) throw InputError("--still must be a finite time in seconds");
      if (job.width < 16 || job.height < 16 || job.width > 8192 || job.height > 8192)
        throw InputError("--size " + opt->size + " is out of range (16..8192 each)");
      const render::Image img = render::render_still(scene, *opt->still, job.width, job.height, job.gl);
      std::error_code ec;
      std::filesystem::create_directories(opt->out, ec);
      if (!std::filesystem::is_directory(opt->out)) throw OutputError(opt->out + ": cannot create the output folder");
      const std::string path = (std::filesystem::path(opt->out) / "still.png").string();
      render::write_png(path, img);
      std::printf("wrote %s (t = %.1f s, %dx%d)\n", path.c_str(), *opt->still, job.width, job.height);
      return 0;
    }
    job.fps = opt->fps;
    job.speed = opt->speed;
    job.t_from_s = opt->from;
    job.t_to_s = opt->to.value_or(scene.t_end_s());
    job.png_dir = opt->out;
    job.mp4 = opt->mp4;
    job.dry_run = opt->dry_run;
    if (auto e = render::find_error_in_video_job(job)) throw InputError(*e);
    const int n = render::video_frame_count(job);
    ProgressBar bar(n, "frames");
    const render::VideoStats st = render::render_video(scene, job, [&](int, int) { bar.advance(); });
    std::printf("rendered %d frames of %dx%d (t = %.1f .. %.1f s, %.3g s per frame) in %.1f s: %.1f frames/s drawn, "
                "%.1f frames/s with encoding [%s, %s]\n",
                st.frames, job.width, job.height, job.t_from_s, render::video_frame_time(job, n - 1),
                job.speed / job.fps, st.wall_s, st.frames / std::max(1e-9, st.draw_s), st.frames / std::max(1e-9, st.wall_s),
                opt->gl.c_str(), st.gl.c_str());
    if (!job.png_dir.empty()) std::printf("wrote %s/frame-000000.png ... frame-%06d.png\n", job.png_dir.c_str(), n - 1);
    if (!job.mp4.empty()) std::printf("wrote %s\n", job.mp4.c_str());
    return 0;
  };
}

}  // namespace aeos::cli
