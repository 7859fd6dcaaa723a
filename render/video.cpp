#include "render/video.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/io/errors.hpp"
#include "render/canvas.hpp"
#include "render/frame_writer.hpp"

namespace aeos::render {

namespace fs = std::filesystem;

std::optional<std::string> find_error_in_video_job(const VideoJob& j) {
  if (j.width < 16 || j.height < 16 || j.width > 8192 || j.height > 8192)
    return "--size " + std::to_string(j.width) + "x" + std::to_string(j.height) + " is out of range (16..8192 each)";
  if (j.fps < 1 || j.fps > 240) return "--fps " + std::to_string(j.fps) + " is out of range (1..240)";
  if (!(j.speed > 0.0) || !std::isfinite(j.speed)) return "--speed must be a positive number of simulated seconds per second";
  if (!std::isfinite(j.t_from_s) || !std::isfinite(j.t_to_s) || j.t_to_s < j.t_from_s)
    return "--from/--to: need from <= to (got " + std::to_string(j.t_from_s) + " and " + std::to_string(j.t_to_s) + ")";
  if (video_frame_count(j) > 1000000) return "more than a million frames: raise --speed or shorten --from/--to";
  if (j.png_dir.empty() && j.mp4.empty() && !j.dry_run) return "nothing to write: give --out DIR and/or --mp4 FILE";
  return std::nullopt;
}

int video_frame_count(const VideoJob& j) {
  const double steps = (j.t_to_s - j.t_from_s) * j.fps / j.speed;
  return static_cast<int>(std::floor(steps + 1e-9)) + 1;
}

double video_frame_time(const VideoJob& j, int k) { return j.t_from_s + k * (j.speed / j.fps); }

namespace {

// Encodes frames on a second thread (PNG and/or the ffmpeg pipe); at most 3 frames in flight.
class EncoderThread {
 public:
  EncoderThread(std::string png_dir, Mp4Writer* mp4) : png_dir_(std::move(png_dir)), mp4_(mp4) {
    th_ = std::thread([this] { run(); });
  }
  ~EncoderThread() {
    try {
      stop();
    } catch (...) {  // already failing: the first error is the one reported
    }
  }
  void push(int k, Image&& img) {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [&] { return q_.size() < 3 || !error_.empty(); });
    if (!error_.empty()) throw OutputError(error_);
    q_.emplace_back(k, std::move(img));
    cv_.notify_all();
  }
  void stop() {
    {
      std::lock_guard<std::mutex> lk(m_);
      done_ = true;
      cv_.notify_all();
    }
    if (th_.joinable()) th_.join();
    if (!error_.empty()) {
      const std::string e = error_;
      error_.clear();
      throw OutputError(e);
    }
  }

 private:
  void run() {
    for (;;) {
      std::pair<int, Image> item;
      {
        std::unique_lock<std::mutex> lk(m_);
        cv_.wait(lk, [&] { return !q_.empty() || done_; });
        if (q_.empty()) return;
        item = std::move(q_.front());
        q_.pop_front();
        cv_.notify_all();
      }
      try {
        if (!png_dir_.empty()) {
          char name[32];
          std::snprintf(name, sizeof name, "frame-%06d.png", item.first);
          write_png((fs::path(png_dir_) / name).string(), item.second);
        }
        if (mp4_ != nullptr) mp4_->add(item.second);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lk(m_);
        error_ = e.what();
        q_.clear();
        cv_.notify_all();
        return;
      }
    }
  }
  std::string png_dir_;
  Mp4Writer* mp4_;
  std::thread th_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<int, Image>> q_;
  bool done_ = false;
  std::string error_;
};

}  // namespace

VideoStats render_video(const Scene& scene, const VideoJob& job, const std::function<void(int, int)>& progress) {
  if (auto e = find_error_in_video_job(job)) throw InputError(*e);
  const auto t0 = std::chrono::steady_clock::now();
  const int n = video_frame_count(job);
  std::unique_ptr<Mp4Writer> mp4;
  if (!job.mp4.empty()) mp4 = std::make_unique<Mp4Writer>(job.mp4, job.width, job.height, job.fps);
  std::string tmp_dir;
  if (!job.png_dir.empty()) {
    std::error_code ec;
    fs::create_directories(job.png_dir, ec);
    if (!fs::is_directory(job.png_dir)) throw OutputError(job.png_dir + ": cannot create the output folder");
    tmp_dir = (fs::path(job.png_dir) / (".frames-tmp-" + std::to_string(::getpid()))).string();
    fs::create_directories(tmp_dir, ec);
    if (ec) throw OutputError(tmp_dir + ": cannot create (" + ec.message() + ")");
  }
  auto cleanup = [&] {
    std::error_code ec;
    if (!tmp_dir.empty()) fs::remove_all(tmp_dir, ec);
  };
  VideoStats st;
  try {
    auto off = make_offscreen(job.gl, job.width, job.height);
    st.gl = off->gl_description();
    Canvas canvas(job.width, job.height);
    SceneRenderer sr(canvas, scene, job.t_from_s, job.t_to_s);
    sr.render(job.t_from_s);  // warm-up: layout and caches settle
    EncoderThread enc(tmp_dir, mp4.get());
    for (int k = 0; k < n; ++k) {
      const auto d0 = std::chrono::steady_clock::now();
      sr.render(video_frame_time(job, k));
      Image img = off->read_rgba();
      st.draw_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - d0).count();
      enc.push(k, std::move(img));
      if (progress) progress(k + 1, n);
    }
    enc.stop();
    if (mp4) mp4->finish();
    if (!tmp_dir.empty()) {
      for (int k = 0; k < n; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%06d.png", k);
        std::error_code ec;
        fs::rename(fs::path(tmp_dir) / name, fs::path(job.png_dir) / name, ec);
        if (ec) throw OutputError(job.png_dir + ": cannot move " + name + " into place (" + ec.message() + ")");
      }
    }
  } catch (...) {
    cleanup();
    throw;
  }
  cleanup();
  st.frames = n;
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

Image render_still(const Scene& scene, double t_s, int width, int height, GlProvider gl) {
  auto off = make_offscreen(gl, width, height);
  Canvas canvas(width, height);
  SceneRenderer sr(canvas, scene, t_s, t_s);
  sr.render(t_s);
  sr.render(t_s);
  return off->read_rgba();
}

}  // namespace aeos::render
