#pragma once
// Python's `random` stream (CPython 3: MT19937 seeded by init_by_array with the seed's 32-bit
// words, randint(a, b) = a + _randbelow(b - a + 1), _randbelow by getrandbits and rejection), so
// that the authors' RRT* (random.seed(0), then randint for each coordinate) can be replayed.
// Contract: for a seed s >= 0, next_uint32() returns the words random.getrandbits(32) returns
// after random.seed(s), and randint(a, b) what random.randint(a, b) returns, for b - a < 2^32.
#include <array>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

namespace urabench::planners {

class PythonRandom {
 public:
  explicit PythonRandom(std::uint64_t seed) {
    std::vector<std::uint32_t> key;
    for (std::uint64_t s = seed; s != 0; s >>= 32) key.push_back(static_cast<std::uint32_t>(s));
    if (key.empty()) key.push_back(0);  // seed 0: one zero word
    init_by_array(key);
  }

  std::uint32_t next_uint32() {
    if (index_ >= kN) twist();
    std::uint32_t y = state_[index_++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    y ^= y >> 18;
    return y;
  }

  // random.randint(a, b), a <= b.
  int randint(int a, int b) {
    const auto n = static_cast<std::uint64_t>(static_cast<std::int64_t>(b) - a + 1);
    const int k = std::bit_width(n);  // n.bit_length(), <= 32
    std::uint64_t r = 0;
    do {
      r = next_uint32() >> (32 - k);
    } while (r >= n);
    return a + static_cast<int>(r);
  }

 private:
  static constexpr int kN = 624, kM = 397;

  void init_genrand(std::uint32_t s) {
    state_[0] = s;
    for (int i = 1; i < kN; ++i) {
      state_[i] = 1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
    }
    index_ = kN;
  }

  void init_by_array(const std::vector<std::uint32_t>& key) {
    init_genrand(19650218u);
    int i = 1;
    std::size_t j = 0;
    for (int k = std::max<int>(kN, static_cast<int>(key.size())); k > 0; --k) {
      state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1664525u)) + key[j] + static_cast<std::uint32_t>(j);
      ++i;
      ++j;
      if (i >= kN) {
        state_[0] = state_[kN - 1];
        i = 1;
      }
      if (j >= key.size()) j = 0;
    }
    for (int k = kN - 1; k > 0; --k) {
      state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
      ++i;
      if (i >= kN) {
        state_[0] = state_[kN - 1];
        i = 1;
      }
    }
    state_[0] = 0x80000000u;
    index_ = kN;
  }

  void twist() {
    const auto mix = [&](int a, int b, int c) {
      const std::uint32_t y = (state_[a] & 0x80000000u) | (state_[b] & 0x7fffffffu);
      state_[a] = state_[c] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
    };
    int kk = 0;
    for (; kk < kN - kM; ++kk) mix(kk, kk + 1, kk + kM);
    for (; kk < kN - 1; ++kk) mix(kk, kk + 1, kk + kM - kN);
    mix(kN - 1, 0, kM - 1);
    index_ = 0;
  }

  std::array<std::uint32_t, kN> state_{};
  int index_ = kN;
};

}  // namespace urabench::planners
