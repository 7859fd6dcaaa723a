// A progress bar on stderr for long runs: redrawn in place on a terminal, a line every 10 % in logs.
#pragma once
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace aeos::cli {

class ProgressBar {
 public:
  ProgressBar(long total, std::string what) : total_(total), what_(std::move(what)), tty_(::isatty(2)) {}

  /// Marks the first `n` items as done by an earlier run (a resume): shown, but not counted in the
  /// rate, which would otherwise read thousands a second and an ETA of a second.
  void resume_from(long n) { done_ = base_ = n; }

  /// Marks `n` more items done; `note` is appended to the line (e.g. the current loss).
  void advance(long n = 1, const std::string& note = "") {
    done_ += n;
    const double frac = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
    const int decile = static_cast<int>(frac * 10.0);
    if (!tty_ && decile == last_decile_ && done_ != total_) return;
    last_decile_ = decile;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = el > 0 ? static_cast<double>(done_ - base_) / el : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    constexpr int kWidth = 30;
    const int fill = static_cast<int>(frac * kWidth);
    std::fprintf(stderr, "%s[%s%s] %ld/%ld %s  %.1f/s  %s %02d:%02d%s%s", tty_ ? "\r" : "",
                 std::string(static_cast<size_t>(fill), '#').c_str(),
                 std::string(static_cast<size_t>(kWidth - fill), '.').c_str(), done_, total_, what_.c_str(), rate,
                 done_ == total_ ? "took" : "eta", static_cast<int>((done_ == total_ ? el : eta) / 60),
                 static_cast<int>(done_ == total_ ? el : eta) % 60, note.empty() ? "" : "  ", note.c_str());
    if (!tty_ || done_ == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  long total_, done_ = 0, base_ = 0;
  std::string what_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace aeos::cli
