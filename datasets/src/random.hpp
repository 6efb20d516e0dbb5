#pragma once
// Portable seeded randomness for datasets and problems. std:: distributions differ between
// standard libraries, so everything here is built on SplitMix64 (Steele, Lea, Flood 2014) and
// gives the same scenes and problems everywhere for a seed.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include "urabench/core/fnv1a.hpp"

namespace urabench::datasets::detail {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // [0, n), n > 0; the modulo bias is below 2^-40 for the sizes used here.
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  double normal() {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

// FNV-1a: a stable hash of names (std::hash is not stable across libraries).
inline std::uint64_t hash_name(std::string_view s) { return core::fnv1a(s); }

inline std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  return SplitMix64(a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2))).next();
}

}  // namespace urabench::datasets::detail
