// aeos demo: the main job. On the embedded default scenario: generate an instance, run every
// scheduler available (a scheduler that cannot run, e.g. dqn without its model, is reported and
// skipped), and write a report (report.md and a self-contained report.html with the PNGs embedded)
// with the comparison table, charts, key frames and the video of the best schedule. Everything is
// written into a temp folder that replaces the output folder only when all of it succeeded.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "app/cli/commands.hpp"
#include "app/cli/validators.hpp"
#include "app/cli/progress.hpp"
#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/scenario_json.hpp"
#include "core/schedule/schedule_json.hpp"
#include "core/schedule/schedulers.hpp"
#include "render/charts.hpp"
#include "render/frame_writer.hpp"
#include "render/video.hpp"

namespace aeos::cli {

namespace {

namespace fs = std::filesystem;

std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t v = (static_cast<uint32_t>(in[i]) << 16) | (i + 1 < in.size() ? in[i + 1] << 8 : 0) |
                       (i + 2 < in.size() ? in[i + 2] : 0);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? k[v & 63] : '=';
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

struct AlgoResult {
  std::string name;
  bool ok = false;
  std::string error;
  Schedule schedule;
  ScheduleMetrics metrics;
};

struct Figure {
  std::string file, caption;
  std::vector<uint8_t> png;
};

std::string f2(double v, const char* f = "%.2f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

Runner add_demo(CLI::App& app) {
  struct Options {
    std::string out = "out/demo", gl = "osmesa", size = "960x540";
    int n = 100, fps = 30;
    uint64_t seed = 1;
    double speed = 60.0;
    bool no_video = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("demo", "The main job: every scheduler on the default scenario, with a report");
  sub->add_option("-o,--output", opt->out, "Report folder (replaced when the run succeeds)")->default_val("out/demo");
  sub->add_option("--n", opt->n, "Number of targets")->default_val(100)->check(CLI::Range(1, 2000));
  sub->add_option("--seed", opt->seed, "Instance seed")->default_val(1)->check(seed_validator());
  sub->add_option("--gl", opt->gl, "Offscreen OpenGL: osmesa or egl")->default_val("osmesa");
  sub->add_option("--video-size", opt->size, "Video frame size")->default_val("960x540");
  sub->add_option("--fps", opt->fps, "Video frames per second")->default_val(30)->check(CLI::Range(1, 120));
  sub->add_option("--speed", opt->speed, "Simulated seconds per video second")->default_val(60.0)->check(finite_positive());
  sub->add_flag("--no-video", opt->no_video, "Skip the video");
  return [opt] {
    const auto t_start = std::chrono::steady_clock::now();
    const render::GlProvider gl = render::parse_gl_provider(opt->gl);
    int vw = 0, vh = 0;
    {
      char x = 0, extra = 0;
      if (std::sscanf(opt->size.c_str(), "%d%c%d%c", &vw, &x, &vh, &extra) != 3 || x != 'x')
        throw InputError("--video-size '" + opt->size + "': expected WIDTHxHEIGHT, e.g. 960x540");
    }
    const fs::path out(opt->out);
    const fs::path tmp = out.string() + ".tmp-" + std::to_string(::getpid());
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp, ec);
    if (ec) throw OutputError(tmp.string() + ": cannot create (" + ec.message() + ")");
    try {
      // 1. Instance and every scheduler.
      const Scenario sc = default_scenario();
      const Instance inst = generate_instance(sc, opt->n, opt->seed);
      write_file_atomic((tmp / "instance.json").string(), instance_to_json(inst).dump(1) + "\n");
      const SchedulingGraph graph(inst);
      SchedulerOptions so;
      const Schedule best_exact = schedule_exact(graph, so);
      std::optional<double> optimum;
      if (best_exact.report.proven_optimal) optimum = best_exact.total_profit();
      std::vector<AlgoResult> results;
      const auto names = scheduler_names();
      for (const std::string& name : names) {
        AlgoResult r;
        r.name = name;
        try {
          r.schedule = run_scheduler(name, graph, so);
          r.metrics = compute_metrics(r.schedule, MetricsConfig{}, optimum);
          r.ok = true;
          write_file_atomic((tmp / ("schedule-" + name + ".json")).string(),
                            schedule_to_json(inst, r.schedule, r.metrics).dump(1) + "\n");
          std::printf("%-15s profit %7.3f  %5.1f %% of optimum  %3d images  precision %5.1f %%  (%.1f ms)\n",
                      name.c_str(), r.metrics.profit, r.metrics.profit_pct_of_optimum.value_or(0.0),
                      r.metrics.n_scheduled, 100.0 * r.metrics.precision, 1000.0 * r.schedule.report.wall_s);
        } catch (const InputError& e) {
          r.error = e.what();
          std::fprintf(stderr, "demo: %s skipped: %s\n", name.c_str(), e.what());
        }
        results.push_back(std::move(r));
      }
      const AlgoResult* best = nullptr;
      for (const AlgoResult& r : results)
        if (r.ok && (best == nullptr || r.metrics.profit > best->metrics.profit + 1e-12)) best = &r;
      if (best == nullptr) throw InputError("no scheduler could run");

      // 2. Charts: profit and precision per algorithm and N (like the paper's Figs. 4 and 5), the
      // windows' durations, and how many windows are open over time.
      std::vector<Figure> figs;
      auto add_fig = [&](const std::string& file, const std::string& caption, const render::Image& img) {
        Figure f{file, caption, render::encode_png(img)};
        write_file_atomic((tmp / file).string(), std::string(f.png.begin(), f.png.end()));
        figs.push_back(std::move(f));
      };
      {
        render::GroupedBarChart profit, prec;
        profit.title = "Profit per algorithm and N (default scenario, seed " + std::to_string(opt->seed) + ")";
        profit.y_label = "profit (eq. 4a)";
        profit.x_label = prec.x_label = "number of targets N";
        prec.title = "Precision per algorithm and N";
        prec.y_label = "precision, %";
        prec.y_max = 100.0;
        const std::vector<int> sizes{40, 60, 80, 100};
        std::vector<std::string> ok_names;
        for (const AlgoResult& r : results)
          if (r.ok) ok_names.push_back(r.name);
        profit.series = prec.series = ok_names;
        profit.values.assign(ok_names.size(), std::vector<double>(sizes.size(), 0.0));
        prec.values = profit.values;
        for (size_t g = 0; g < sizes.size(); ++g) {
          profit.groups.push_back("N = " + std::to_string(sizes[g]));
          prec.groups.push_back("N = " + std::to_string(sizes[g]));
          const Instance in_g = sizes[g] == opt->n ? inst : generate_instance(sc, sizes[g], opt->seed);
          const SchedulingGraph gg(in_g);
          for (size_t k = 0; k < ok_names.size(); ++k) {
            const Schedule s = run_scheduler(ok_names[k], gg, so);
            const ScheduleMetrics m = compute_metrics(s);
            profit.values[k][g] = m.profit;
            prec.values[k][g] = 100.0 * m.precision;
          }
        }
        add_fig("profit.png", "Profit per algorithm and N (one instance per N, seed " + std::to_string(opt->seed) + ")",
                render::render_chart(profit, 1280, 720, gl));
        add_fig("precision.png", "Precision (useful images / images taken) per algorithm and N",
                render::render_chart(prec, 1280, 720, gl));
        render::Histogram wh;
        wh.title = "Visible-window durations (N = " + std::to_string(opt->n) + ")";
        wh.x_label = "window duration, s";
        wh.y_label = "targets";
        for (const Target& t : inst.targets) wh.values.push_back(t.window.duration_s());
        wh.bins = 17, wh.lo = 15.0, wh.hi = 185.0;
        add_fig("windows.png", "Visible-window durations (Table I: 18-185 s)", render::render_chart(wh, 1280, 720, gl));
        render::LineChart occ;
        occ.title = "Occupancy: visible windows open at each time";
        occ.x_label = "t, s";
        occ.y_label = "windows open";
        render::LineSeries os{"open windows", {}, {}};
        for (double t = 0.0; t <= sc.observation_period_s; t += 2.0) {
          int n_open = 0;
          for (const Target& tg : inst.targets) n_open += tg.window.start_s <= t && t <= tg.window.end_s;
          os.x.push_back(t);
          os.y.push_back(n_open);
        }
        occ.series.push_back(os);
        add_fig("occupancy.png", "How many targets are visible at each time", render::render_chart(occ, 1280, 720, gl));
      }

      // 3. Key frames of the best schedule, and its video.
      const render::Scene scene(inst, best->schedule,
                                {100.0, best->name + " - default scenario, N = " + std::to_string(opt->n) + ", seed " +
                                            std::to_string(opt->seed)});
      std::vector<Figure> frames;
      for (double frac : {0.2, 0.5, 0.8}) {
        const double t = frac * sc.observation_period_s;
        Figure f{"frame-t" + std::to_string(static_cast<int>(t)) + ".png",
                 best->name + " at t = " + std::to_string(static_cast<int>(t)) + " s",
                 render::encode_png(render::render_still(scene, t, 1280, 720, gl))};
        write_file_atomic((tmp / f.file).string(), std::string(f.png.begin(), f.png.end()));
        frames.push_back(std::move(f));
      }
      std::string video_note;
      std::string video_file;
      double video_s = 0.0;
      if (opt->no_video) {
        video_note = "video skipped (--no-video)";
      } else if (!render::find_ffmpeg()) {
        video_note = "no video: ffmpeg is not on the PATH";
        std::fprintf(stderr, "demo: %s\n", video_note.c_str());
      } else {
        render::VideoJob job;
        job.width = vw, job.height = vh, job.fps = opt->fps, job.speed = opt->speed;
        job.t_from_s = 0.0, job.t_to_s = sc.observation_period_s;
        job.mp4 = (tmp / "best.mp4").string();
        job.gl = gl;
        const int n = render::video_frame_count(job);
        ProgressBar bar(n, "video frames");
        const render::VideoStats st = render::render_video(scene, job, [&](int, int) { bar.advance(); });
        video_s = st.wall_s;
        video_file = "best.mp4";
        video_note = "best.mp4: " + best->name + ", " + std::to_string(st.frames) + " frames of " + opt->size + " at " +
                     std::to_string(opt->fps) + " fps, " + f2(opt->speed, "%.0f") + " simulated s per video s (" +
                     f2(st.frames / std::max(1e-9, st.draw_s), "%.0f") + " frames/s drawn, " + f2(st.wall_s, "%.1f") +
                     " s with encoding)";
      }

      // 4. The report.
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      std::string table = "| algorithm | profit | % of optimum | images | useful | precision % | discarded | "
                          "manoeuvres s | wasted energy kJ | time ms |\n|---|---|---|---|---|---|---|---|---|---|\n";
      for (const AlgoResult& r : results) {
        if (!r.ok) {
          table += "| " + r.name + " | not run: " + r.error + " | | | | | | | | |\n";
          continue;
        }
        const ScheduleMetrics& m = r.metrics;
        table += "| " + r.name + (best == &r ? " (best)" : "") + " | " + f2(m.profit, "%.3f") + " | " +
                 (m.profit_pct_of_optimum ? f2(*m.profit_pct_of_optimum, "%.1f") : "-") + " | " +
                 std::to_string(m.n_scheduled) + " | " + std::to_string(m.n_useful) + " | " +
                 f2(100.0 * m.precision, "%.1f") + " | " + std::to_string(m.discarded) + " | " +
                 f2(m.manoeuvre_s, "%.1f") + " | " + f2(m.wasted_energy_j / 1000.0, "%.1f") + " | " +
                 f2(1000.0 * r.schedule.report.wall_s, "%.2f") + " |\n";
      }
      const std::string intro =
          "Default scenario (" + sc.name + "), N = " + std::to_string(opt->n) + " targets, seed " +
          std::to_string(opt->seed) + ": " + std::to_string(inst.nodes.size()) + " candidate nodes over " +
          f2(sc.observation_period_s, "%.1f") + " s. Every scheduler ran on the same instance; the optimum (exact) is " +
          (optimum ? f2(*optimum, "%.3f")
                   : "not proven (exact " + best_exact.report.stopped + "; upper bound " +
                         f2(best_exact.report.upper_bound.value_or(0.0), "%.3f") + ")") +
          ". Best schedule: **" + best->name + "**.";
      std::string md = "# AEOS Planner demo report\n\n" + intro + "\n\n## Comparison\n\n" + table + "\n## Charts\n\n";
      for (const Figure& f : figs) md += "![" + f.caption + "](" + f.file + ")\n\n*" + f.caption + "*\n\n";
      md += "## Key frames of the best schedule\n\n";
      for (const Figure& f : frames) md += "![" + f.caption + "](" + f.file + ")\n\n*" + f.caption + "*\n\n";
      md += "## Video\n\n" + video_note + "\n\n";
      md += "Generated by `aeos demo` in " + f2(wall, "%.1f") + " s. Colours: Okabe-Ito palette (docs/rendering.md).\n";
      write_file_atomic((tmp / "report.md").string(), md);

      std::string html =
          "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>AEOS Planner demo report</title>\n"
          "<style>body{font-family:sans-serif;max-width:1320px;margin:2em auto;color:#222}"
          "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px 8px;text-align:right}"
          "td:first-child,th:first-child{text-align:left}img,video{max-width:100%;border:1px solid #ccc}"
          "figure{margin:1.5em 0}figcaption{color:#555}</style></head><body>\n<h1>AEOS Planner demo report</h1>\n";
      std::string intro_html = html_escape(intro);
      const size_t b0 = intro_html.find("**"), b1 = intro_html.rfind("**");
      if (b0 != std::string::npos && b1 > b0) {
        intro_html.replace(b1, 2, "</b>");
        intro_html.replace(b0, 2, "<b>");
      }
      html += "<p>" + intro_html + "</p>\n<h2>Comparison</h2>\n<table>\n<tr><th>algorithm</th><th>profit</th><th>% of "
              "optimum</th><th>images</th><th>useful</th><th>precision %</th><th>discarded</th><th>manoeuvres s</th>"
              "<th>wasted energy kJ</th><th>time ms</th></tr>\n";
      for (const AlgoResult& r : results) {
        if (!r.ok) {
          html += "<tr><td>" + html_escape(r.name) + "</td><td colspan=\"9\" style=\"text-align:left\">not run: " +
                  html_escape(r.error) + "</td></tr>\n";
          continue;
        }
        const ScheduleMetrics& m = r.metrics;
        html += "<tr><td>" + html_escape(r.name) + (best == &r ? " <b>(best)</b>" : "") + "</td><td>" +
                f2(m.profit, "%.3f") + "</td><td>" +
                (m.profit_pct_of_optimum ? f2(*m.profit_pct_of_optimum, "%.1f") : "-") + "</td><td>" +
                std::to_string(m.n_scheduled) + "</td><td>" + std::to_string(m.n_useful) + "</td><td>" +
                f2(100.0 * m.precision, "%.1f") + "</td><td>" + std::to_string(m.discarded) + "</td><td>" +
                f2(m.manoeuvre_s, "%.1f") + "</td><td>" + f2(m.wasted_energy_j / 1000.0, "%.1f") + "</td><td>" +
                f2(1000.0 * r.schedule.report.wall_s, "%.2f") + "</td></tr>\n";
      }
      html += "</table>\n<h2>Charts</h2>\n";
      auto fig_html = [&](const Figure& f) {
        return "<figure><img alt=\"" + html_escape(f.caption) + "\" src=\"data:image/png;base64," + base64(f.png) +
               "\"><figcaption>" + html_escape(f.caption) + "</figcaption></figure>\n";
      };
      for (const Figure& f : figs) html += fig_html(f);
      html += "<h2>Key frames of the best schedule</h2>\n";
      for (const Figure& f : frames) html += fig_html(f);
      html += "<h2>Video</h2>\n";
      if (!video_file.empty())
        html += "<video controls src=\"" + video_file + "\"></video>\n";
      html += "<p>" + html_escape(video_note) + " (the video is the one file kept beside the report, not embedded)</p>\n";
      html += "<p>Generated by <code>aeos demo</code> in " + f2(wall, "%.1f") +
              " s. Colours: Okabe-Ito palette, colour-blind safe (docs/rendering.md).</p>\n</body></html>\n";
      write_file_atomic((tmp / "report.html").string(), html);

      // 5. Into place.
      fs::remove_all(out, ec);
      if (out.has_parent_path()) fs::create_directories(out.parent_path(), ec);
      fs::rename(tmp, out, ec);
      if (ec) throw OutputError(out.string() + ": cannot move the report into place (" + ec.message() + ")");
      std::printf("wrote %s/report.html and report.md (%zu schedulers, best %s, %s) in %.1f s (video %.1f s)\n",
                  out.c_str(), results.size(), best->name.c_str(), video_note.c_str(), wall, video_s);
    } catch (...) {
      fs::remove_all(tmp, ec);
      throw;
    }
    return 0;
  };
}

}  // namespace aeos::cli
