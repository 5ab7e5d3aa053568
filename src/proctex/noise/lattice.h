#pragma once
// Per-seed random tables that define every lattice noise: a permutation that hashes integer
// lattice points, random values for value and white noise, and random feature-point offsets for
// cellular noise. Seed 0 uses Ken Perlin's published permutation, so 3D gradient noise is his
// reference noise.
#include <cstdint>
#include <memory>

namespace proctex::noise {

struct Lattice {
  // perm[i] = p[i & 255], doubled as in Perlin's reference so that perm[perm[i] + j] needs no mask.
  std::int32_t perm[512];
  // The same permutation as bytes, for AVX-512 byte-permute look-ups (vpermi2b).
  alignas(64) std::uint8_t perm_bytes[256];
  // Random values in [-1, 1], indexed by a lattice hash (0..255).
  float value[256];
  // The same floats as four byte planes (value_bytes[byte][hash], byte 0 the lowest), for AVX-512.
  alignas(64) std::uint8_t value_bytes[4][256];
  // Random offsets in [0, 1) per axis for cellular feature points, indexed by a lattice hash.
  float feature[4][256];
  // The same floats split into their four bytes (feature_bytes[axis][byte][hash], byte 0 the
  // lowest), for AVX-512 byte-permute look-ups that are then put back together.
  alignas(64) std::uint8_t feature_bytes[4][4][256];
  std::uint32_t seed = 0;
};

// The tables for `seed`, built on first use and shared; safe to call from many threads.
std::shared_ptr<const Lattice> lattice_for_seed(std::uint32_t seed);

// Ken Perlin's permutation of 0..255 from "Improving Noise" (SIGGRAPH 2002) and his reference
// implementation ImprovedNoise.java.
extern const std::uint8_t kPerlinPermutation[256];

}  // namespace proctex::noise
