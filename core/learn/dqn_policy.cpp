// Greedy inference with a trained model, and the "dqn" entry of the scheduler registry.
#include <torch/torch.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <unistd.h>

#include "core/io/errors.hpp"
#include "core/learn/batch.hpp"
#include "core/learn/dqn.hpp"
#include "core/learn/model_file.hpp"
#include "core/schedule/environment.hpp"

#ifndef AEOS_SOURCE_ASSETS_DIR
#define AEOS_SOURCE_ASSETS_DIR ""
#endif

namespace aeos {

namespace {
constexpr int64_t kDenseNodes = 1024;  // a dense [n, n] bias of 4 MB and below
constexpr int64_t kRowBlock = 256;     // rows per attention block above it
}  // namespace

struct DqnPolicy::Impl {
  learn::LoadedModel model;
  mutable std::mutex mutex;  // torch modules are not documented as safe for concurrent forward
};

DqnPolicy::DqnPolicy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DqnPolicy::~DqnPolicy() = default;

std::shared_ptr<const DqnPolicy> DqnPolicy::load(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  impl->model = learn::load_model(path);
  return std::shared_ptr<const DqnPolicy>(new DqnPolicy(std::move(impl)));
}

const DqnModelInfo& DqnPolicy::info() const { return impl_->model.info; }

Schedule DqnPolicy::schedule(const SchedulingGraph& graph) const {
  const auto t0 = std::chrono::steady_clock::now();
  torch::NoGradGuard no_grad;
  static const bool threads_set = (learn::set_compute_threads(1), true);  // inference: one core
  (void)threads_set;
  Environment env(graph);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  learn::QNetwork& net = impl_->model.net;
  while (!env.done()) {
    learn::StateView s{&graph, env.last(), env.available()};
    // Small states (every N the models were trained on) in one dense forward; large ones with the
    // attention in row blocks, so memory stays linear in the node count (issue 7, N = 2000).
    const bool dense = static_cast<int64_t>(s.available.size()) < kDenseNodes;
    const learn::Batch b = learn::make_batch({&s}, impl_->model.features, dense);
    const torch::Tensor q =
        (dense ? net->forward(b.x, b.bias)
               : net->forward_rows(b.x, [&](int64_t r0, int64_t r1) { return learn::make_bias_rows(s, r0, r1); },
                                   kRowBlock))
            .masked_fill(b.actions.logical_not(), -1e30f);
    env.step(s.available[static_cast<size_t>(q.argmax(1).item<int64_t>() - 1)]);
  }
  Schedule out = env.schedule();
  out.algorithm = "dqn";
  out.report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string default_model_path() {
  if (const char* env = std::getenv("AEOS_MODEL"); env && *env) return env;
  namespace fs = std::filesystem;
  // Installed layout first (<prefix>/bin/aeos, <prefix>/share/aeos/models), then the source tree.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "aeos" / "models" / "dqn-n40.pt";
    if (fs::exists(installed)) return installed.string();
  }
  return (fs::path(AEOS_SOURCE_ASSETS_DIR) / "models" / "dqn-n40.pt").string();
}

void register_dqn_scheduler() {
  register_scheduler("dqn", [](const SchedulingGraph& graph, const SchedulerOptions& options) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const DqnPolicy>> cache;
    const std::string path = options.model_path.empty() ? default_model_path() : options.model_path;
    std::shared_ptr<const DqnPolicy> policy;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto& slot = cache[path];
      if (!slot) slot = DqnPolicy::load(path);
      policy = slot;
    }
    return policy->schedule(graph);
  });
}

}  // namespace aeos
