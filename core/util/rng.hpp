// The one random number generator of an instance or a run, passed by reference, never global.
// mt19937_64's output sequence is fixed by the C++ standard; the conversion to doubles is ours
// (the standard distributions differ between library implementations), so a seed gives the same
// numbers with any compiler.
#pragma once
#include <cstdint>
#include <random>

namespace aeos {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  uint64_t next_u64() { return engine_(); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// The engine itself, for saving and restoring its state (operator<< / >>).
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace aeos
