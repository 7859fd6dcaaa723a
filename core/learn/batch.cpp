#include "core/learn/batch.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <vector>

#include "core/schedule/environment.hpp"

namespace aeos::learn {

namespace {
constexpr float kMasked = -1e9f;  // exp() of it is exactly 0 next to any real score
}  // namespace

int feature_count(FeatureSet) { return 3; }

void set_compute_threads(int threads) {
  torch::set_num_threads(threads);
  using SetThreads = void (*)(int);
  for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads"})
    if (auto fn = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, name))) fn(1);
}

int position_of(const StateView& s, int v) {
  const auto it = std::lower_bound(s.available.begin(), s.available.end(), v);
  return 1 + static_cast<int>(it - s.available.begin());
}

void fill_bias_rows(const StateView& s, int64_t n, int64_t r0, int64_t r1, float* out) {
  const auto m = static_cast<int64_t>(s.available.size());
  std::fill(out, out + (r1 - r0) * n, kMasked);
  // The available set as a bitset and each node's tensor position: a row is then the successor
  // words ANDed with it, visited bit by bit, instead of m single-bit tests (that loop was 9 % of
  // an N = 80 training, measured with perf).
  const int nodes = s.graph->size();
  Bitset avail(nodes);
  std::vector<int32_t> pos(static_cast<size_t>(nodes), 0);
  for (int64_t k = 0; k < m; ++k) {
    const int v = s.available[static_cast<size_t>(k)];
    avail.set(v);
    pos[static_cast<size_t>(v)] = static_cast<int32_t>(k + 1);
  }
  const auto& aw = avail.words();
  for (int64_t i = r0; i < r1; ++i) {
    float* row = out + (i - r0) * n;
    row[i] = 0.0f;
    if (i == 0) {
      std::fill(row + 1, row + 1 + m, 0.0f);  // last -> every available node
    } else if (i <= m) {
      // Node indices follow targets, not time, so a successor may sit on either side.
      const auto& sw = s.graph->successors(s.available[static_cast<size_t>(i - 1)]).words();
      for (size_t w = 0; w < aw.size(); ++w)
        for (uint64_t x = aw[w] & sw[w]; x; x &= x - 1)
          row[pos[w * 64 + static_cast<size_t>(__builtin_ctzll(x))]] = 0.0f;
    }  // padding attends only to itself
  }
}

torch::Tensor make_bias_rows(const StateView& s, int64_t r0, int64_t r1) {
  const auto n = 1 + static_cast<int64_t>(s.available.size());
  torch::Tensor out = torch::empty({1, 1, r1 - r0, n}, torch::kFloat32);
  fill_bias_rows(s, n, r0, r1, out.data_ptr<float>());
  return out;
}

Batch make_batch(const std::vector<const StateView*>& states, FeatureSet features, bool with_bias) {
  const auto b = static_cast<int64_t>(states.size());
  int64_t n = 1;
  for (const StateView* s : states) n = std::max<int64_t>(n, 1 + static_cast<int64_t>(s->available.size()));
  const int64_t f = feature_count(features);
  std::vector<float> x(static_cast<size_t>(b * n * f), 0.0f);
  std::vector<float> mask(with_bias ? static_cast<size_t>(b * n * n) : 0);
  std::vector<uint8_t> act(static_cast<size_t>(b * n), 0);
  for (int64_t k = 0; k < b; ++k) {
    const StateView& s = *states[static_cast<size_t>(k)];
    const Instance& inst = s.graph->instance();
    float* xk = x.data() + k * n * f;
    const auto m = static_cast<int64_t>(s.available.size());
    if (s.last >= 0) {
      const auto feat = node_features(inst, s.last);
      std::copy(feat.begin(), feat.end(), xk);
    }  // the virtual start keeps zero features
    for (int64_t i = 1; i <= m; ++i) {
      const auto feat = node_features(inst, s.available[static_cast<size_t>(i - 1)]);
      std::copy(feat.begin(), feat.end(), xk + i * f);
      act[static_cast<size_t>(k * n + i)] = 1;
    }
    if (with_bias) fill_bias_rows(s, n, 0, n, mask.data() + k * n * n);
  }
  Batch out;
  out.x = torch::from_blob(x.data(), {b, n, f}, torch::kFloat32).clone();
  if (with_bias) out.bias = torch::from_blob(mask.data(), {b, 1, n, n}, torch::kFloat32).clone();
  out.actions = torch::from_blob(act.data(), {b, n}, torch::kUInt8).to(torch::kBool);
  return out;
}

}  // namespace aeos::learn
