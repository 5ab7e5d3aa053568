#include "proctex/noise/lattice.h"

#include <cstring>
#include <map>
#include <mutex>

#include "proctex/base/hash.h"

namespace proctex::noise {

// The permutation published by Ken Perlin (2002), a fact that defines the reference noise.
const std::uint8_t kPerlinPermutation[256] = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,
    103, 30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,
    0,   26,  197, 62,  94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149,
    56,  87,  174, 20,  125, 136, 171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166,
    77,  146, 158, 231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,
    245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187,
    208, 89,  18,  169, 200, 196, 135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186,
    3,   64,  52,  217, 226, 250, 124, 123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212,
    207, 206, 59,  227, 47,  16,  58,  17,  182, 189, 28,  42,  223, 183, 170, 213, 119, 248,
    152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,   129, 22,  39,  253,
    19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,
    242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107,
    49,  192, 214, 31,  181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,
    150, 254, 138, 236, 205, 93,  222, 114, 67,  29,  24,  72,  243, 141, 128, 195, 78,  66,
    215, 61,  156, 180};

namespace {

std::shared_ptr<const Lattice> build(std::uint32_t seed) {
  auto lattice = std::make_shared<Lattice>();
  lattice->seed = seed;
  std::uint8_t p[256];
  if (seed == 0) {
    for (int i = 0; i < 256; ++i) p[i] = kPerlinPermutation[i];
  } else {
    // Fisher-Yates shuffle driven by the seed: an independent permutation per seed.
    for (int i = 0; i < 256; ++i) p[i] = static_cast<std::uint8_t>(i);
    SplitMix64 rng(mix64(seed));
    for (int i = 255; i > 0; --i) {
      int j = static_cast<int>(rng.below(static_cast<std::uint32_t>(i + 1)));
      std::swap(p[i], p[j]);
    }
  }
  for (int i = 0; i < 512; ++i) lattice->perm[i] = p[i & 255];
  for (int i = 0; i < 256; ++i) lattice->perm_bytes[i] = p[i];
  // Lattice values: the 256 stratified levels -1 + (2k + 1) / 256, shuffled by the seed. Every
  // seed's value and white noise then has mean exactly 0 over the table and spans [-1, 1]
  // evenly, where independent uniform draws left seed-dependent biases of a few percent.
  SplitMix64 rng(mix64(0x5eed0000ull + seed));
  for (int k = 0; k < 256; ++k) {
    lattice->value[k] = -1.0f + static_cast<float>(2 * k + 1) / 256.0f;
  }
  for (int i = 255; i > 0; --i) {
    std::swap(lattice->value[i], lattice->value[rng.below(static_cast<std::uint32_t>(i + 1))]);
  }
  for (auto& axis : lattice->feature) {
    for (float& f : axis) f = rng.uniform();
  }
  for (int i = 0; i < 256; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, &lattice->value[i], sizeof bits);
    for (int b = 0; b < 4; ++b) lattice->value_bytes[b][i] = static_cast<std::uint8_t>(bits >> (8 * b));
  }
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 256; ++i) {
      std::uint32_t bits;
      std::memcpy(&bits, &lattice->feature[a][i], sizeof bits);
      for (int b = 0; b < 4; ++b) lattice->feature_bytes[a][b][i] = static_cast<std::uint8_t>(bits >> (8 * b));
    }
  return lattice;
}

}  // namespace

std::shared_ptr<const Lattice> lattice_for_seed(std::uint32_t seed) {
  static std::mutex mutex;
  static std::map<std::uint32_t, std::shared_ptr<const Lattice>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[seed];
  if (!slot) slot = build(seed);
  return slot;
}

}  // namespace proctex::noise
