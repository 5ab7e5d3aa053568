#pragma once
// Integer hashing and a small deterministic RNG, used to derive per-seed noise tables.
#include <cstdint>

namespace proctex {

// SplitMix64 finaliser (Steele, Lea and Flood 2014, "Fast splittable pseudorandom number
// generators"): a bijective 64-bit mixer with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Deterministic generator: the same seed gives the same sequence on every machine.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}
  constexpr std::uint64_t next() {
    const std::uint64_t z = state_;
    state_ += 0x9e3779b97f4a7c15ull;
    return mix64(z);
  }
  // Skips `count` draws in O(1) (the state only advances by the constant), so that parallel
  // chunks of one sequence give the same numbers as drawing them in order.
  constexpr void skip(std::uint64_t count) { state_ += count * 0x9e3779b97f4a7c15ull; }
  // Uniform integer in [0, bound) by Lemire's multiply-shift (bias below 2^-32 for small bounds).
  constexpr std::uint32_t below(std::uint32_t bound) {
    return static_cast<std::uint32_t>(((next() >> 32) * bound) >> 32);
  }
  // Uniform float in [0, 1) with 24 random bits.
  constexpr float uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }

 private:
  std::uint64_t state_;
};

}  // namespace proctex
