// Counter-based randomness for the weather grids: the value of a cell is a pure function of
// (field seed, cell index), so a grid of any extent is consistent without being stored, and the
// renderer sees exactly the clouds the scheduler saw.
#pragma once
#include <cmath>
#include <cstdint>

namespace aeos {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
inline uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Hash of a seed, a 2-D lattice index and a stream number.
inline uint64_t hash_cell(uint64_t seed, int64_t ix, int64_t iy, uint64_t stream) {
  uint64_t h = mix64(seed ^ mix64(stream));
  h = mix64(h ^ static_cast<uint64_t>(ix));
  return mix64(h ^ (static_cast<uint64_t>(iy) * 0x632be59bd9b4e019ULL));
}

/// Uniform in the open interval (0, 1) from 53 bits of a hash.
inline double uniform_open01(uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53; }

/// Standard normal deviate (Box-Muller) of a lattice point.
inline double gaussian_cell(uint64_t seed, int64_t ix, int64_t iy, uint64_t stream) {
  const double u1 = uniform_open01(hash_cell(seed, ix, iy, 2 * stream));
  const double u2 = uniform_open01(hash_cell(seed, ix, iy, 2 * stream + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace aeos
