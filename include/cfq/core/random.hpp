// The one random engine of cfq: xoshiro256** seeded through SplitMix64, with distributions written out here
// so that a seed gives the same numbers on every standard library (std:: distributions are
// implementation-defined). Every draw of a run comes from an engine the run owns; there is no global engine.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include "cfq/core/checksum.hpp"

namespace cfq::core {

// SplitMix64: a good 64-bit mixer, used to expand seeds.
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

// A seed derived from a root seed, a name and an index, so that (scenario seed, variant, run) gives every run
// its own independent stream whatever order the runs are executed in.
[[nodiscard]] constexpr std::uint64_t derive_seed(std::uint64_t root, std::string_view name,
                                                  std::uint64_t index) {
  const std::uint64_t hash = fnv1a(name);
  std::uint64_t state = root ^ (hash * 0x9E3779B97F4A7C15ULL);
  (void)splitmix64(state);
  state ^= index * 0xD1B54A32D192ED03ULL;
  return splitmix64(state);
}

class Random {
 public:
  using result_type = std::uint64_t;

  explicit constexpr Random(std::uint64_t seed = 1) { reseed(seed); }

  constexpr void reseed(std::uint64_t seed) {
    std::uint64_t state = seed;
    for (std::uint64_t& word : s_) word = splitmix64(state);
  }

  [[nodiscard]] static constexpr result_type min() { return 0; }
  [[nodiscard]] static constexpr result_type max() { return ~std::uint64_t{0}; }

  constexpr result_type operator()() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() { return static_cast<double>((*this)() >> 11U) * 0x1.0p-53; }

  // Uniform in {0, ..., n - 1} for n >= 1, without bias (Lemire's multiply-and-reject).
  constexpr std::uint32_t below(std::uint32_t n) {
    std::uint64_t product = static_cast<std::uint64_t>(static_cast<std::uint32_t>((*this)() >> 32U)) * n;
    auto low = static_cast<std::uint32_t>(product);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        product = static_cast<std::uint64_t>(static_cast<std::uint32_t>((*this)() >> 32U)) * n;
        low = static_cast<std::uint32_t>(product);
      }
    }
    return static_cast<std::uint32_t>(product >> 32U);
  }

  constexpr bool bernoulli(double p) { return uniform() < p; }

  // Standard normal by Box-Muller (one of the pair; simple and exactly reproducible).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t s_[4]{};
};

}  // namespace cfq::core
