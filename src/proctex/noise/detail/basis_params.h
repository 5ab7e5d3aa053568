#pragma once
// Everything a basis kernel needs, resolved from a BasisSpec once per Noise.
#include <cstdint>

#include "proctex/noise/lattice.h"
#include "proctex/noise/noise_spec.h"

namespace proctex::noise::detail {

struct BasisParams {
  const Lattice* lattice = nullptr;
  std::int32_t period[4] = {0, 0, 0, 0};
  bool periodic = false;
  // Periodic simplex noise (simplex_periodic.h): lattice periods, multiples of 3, and the factor
  // that maps the requested period onto them.
  std::int32_t simplex_period[3] = {768, 768, 768};
  float simplex_scale[3] = {1.0f, 1.0f, 1.0f};
  float gradient_weight = 0.5f;
  CellReturn cell = CellReturn::F1;
  Metric metric = Metric::Euclidean;
  float jitter = 1.0f;
};

// Factors that scale gradient and simplex noise to [-1, 1]: 1 / (1 + 2e-6) / M, where M is the
// largest |value| the noise can take with ANY assignment of gradients to lattice points (so for
// every seed), computed by tools/noise_extrema.cpp:
//   gradient 1D 0.5, 2D 0.707106781, 3D 1.036353811, 4D 1.536582334;
//   simplex 2D 0.010080204, 3D 0.013007157, 4D 0.015929221.
// 3D gradient noise keeps Perlin's reference values (factor 1), so its range is +-1.0363539.
// A particular permutation rarely realises the worst case: seed 0's 4D noise peaks near +-0.8.
inline constexpr float kGradientScale[5] = {0.0f, 1.999996f, 1.4142107f, 1.0f, 0.65079363f};
inline constexpr float kSimplexScale[5] = {0.0f, 0.0f, 99.204143f, 76.880597f, 62.777583f};
inline constexpr double kGradient3dMax = 1.0363539;

}  // namespace proctex::noise::detail
