#include "app/studio/job.hpp"

#include <chrono>

#include "core/schedule/schedulers.hpp"

namespace aeos::studio {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Job::Job(std::string label, std::function<std::string(Control&)> work) : label_(std::move(label)), t0_s_(now_s()) {
  thread_ = std::thread([this, work = std::move(work)] {
    try {
      message_ = work(control_);
    } catch (const Cancelled&) {
      cancelled_ = true;
    } catch (const std::exception& e) {
      if (control_.cancel.load()) cancelled_ = true;
      else error_ = e.what();
    }
    finished_.store(true);
  });
}

Job::~Job() {
  cancel();
  join();
}

void Job::join() {
  if (thread_.joinable()) thread_.join();
}

std::string Job::status() {
  std::lock_guard<std::mutex> lock(control_.mutex);
  return control_.status;
}

double Job::elapsed_s() const { return now_s() - t0_s_; }

}  // namespace aeos::studio
