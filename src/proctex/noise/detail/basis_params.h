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
  float gradient_weight = 0.5f;
  CellReturn cell = CellReturn::F1;
  Metric metric = Metric::Euclidean;
  float jitter = 1.0f;
};

// Factors that scale each gradient and simplex noise to [-1, 1]: 1 / (the largest |value|
// found by maximising the unscaled noise with its analytic gradient from many starts, see
// tools/noise_extrema.cpp). 3D gradient noise keeps Perlin's reference values (factor 1), whose
// largest |value| is about 1.036.
inline constexpr float kGradientScale[5] = {0.0f, 2.0f, 1.0f, 1.0f, 1.0f};
inline constexpr float kSimplexScale[5] = {0.0f, 0.0f, 1.0f, 1.0f, 1.0f};
// The largest |value| of 3D gradient noise (Perlin's reference, unscaled), found the same way.
inline constexpr double kGradient3dMax = 1.0363;

}  // namespace proctex::noise::detail
