// Headless frames of a scene: a still, or a sequence at a fixed simulation step per frame
// (speed / fps seconds), so a video never drops or duplicates a moment whatever the machine's
// speed. Frames go to numbered PNGs and/or an ffmpeg pipe; encoding runs on a second thread while
// the next frame is drawn. Lives in aeos_render_offscreen.
#pragma once
#include <functional>
#include <string>

#include "render/offscreen.hpp"
#include "render/scene.hpp"

namespace aeos::render {

struct VideoJob {
  int width = 1280, height = 720;
  int fps = 30;
  double speed = 50.0;           ///< simulated seconds per video second
  double t_from_s = 0.0, t_to_s = 0.0;
  std::string png_dir;           ///< frame-000000.png ... written here (empty: none)
  std::string mp4;               ///< H.264 file (empty: none)
  GlProvider gl = GlProvider::kOsMesa;
  bool dry_run = false;          ///< draw and read back every frame, write nothing (benchmarks)
};

/// Problems with a job's numbers, as a sentence, or nothing.
std::optional<std::string> find_error_in_video_job(const VideoJob& j);

/// Frames of [t_from, t_to] at step speed / fps, both ends included when the span is a whole
/// number of steps: floor((t_to - t_from) * fps / speed + 1e-9) + 1.
int video_frame_count(const VideoJob& j);
/// Time of frame k.
double video_frame_time(const VideoJob& j, int k);

struct VideoStats {
  int frames = 0;
  double wall_s = 0.0;     ///< everything, encoding included
  double draw_s = 0.0;     ///< drawing and read-back only (the renderer's own speed)
  std::string gl;          ///< GL version / renderer
};

/// Renders the job. PNGs are written into a hidden temp folder inside png_dir and moved into
/// place at the end; the MP4 is renamed into place when ffmpeg succeeds: a failure leaves no
/// partial output. progress(done, total) is called after each frame.
VideoStats render_video(const Scene& scene, const VideoJob& job, const std::function<void(int, int)>& progress = {});

/// One frame at t (two warm-up frames first, so the image is the settled one).
Image render_still(const Scene& scene, double t_s, int width, int height, GlProvider gl = GlProvider::kOsMesa);

}  // namespace aeos::render
