// One piece of long work off the UI thread (a scheduler, an evaluation, a video render): it runs on
// its own thread, reports progress in [0, 1] and a line of status, and stops early when asked.
// The UI polls it every frame; the result is taken on the UI thread once finished() is true.
#pragma once
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace aeos::studio {

class Job {
 public:
  struct Control {
    std::atomic<double> progress{0.0};  ///< 0..1, or negative for "unknown"
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::string status;  ///< guarded by mutex
    void set_status(std::string s) {
      std::lock_guard<std::mutex> lock(mutex);
      status = std::move(s);
    }
  };
  /// `work` runs on the new thread; it returns a message shown when done, or throws (the message
  /// of the exception becomes the job's error; Cancelled marks it cancelled).
  Job(std::string label, std::function<std::string(Control&)> work);
  ~Job();  ///< asks to cancel and joins
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  const std::string& label() const { return label_; }
  bool finished() const { return finished_.load(); }
  double progress() const { return control_.progress.load(); }
  std::string status();
  void cancel() { control_.cancel.store(true); }
  bool cancel_requested() const { return control_.cancel.load(); }
  double elapsed_s() const;
  /// Once finished: the message, or the error (error() non-empty), or cancelled().
  const std::string& message() const { return message_; }
  const std::string& error() const { return error_; }
  bool cancelled() const { return cancelled_; }
  void join();

 private:
  std::string label_;
  Control control_;
  std::atomic<bool> finished_{false};
  std::string message_, error_;
  bool cancelled_ = false;
  double t0_s_;
  std::thread thread_;
};

}  // namespace aeos::studio
