#pragma once
// A compiled Noise: the spec resolved into kernel parameters, one set per octave (periods scale
// with the octave's frequency) and one per warp component.
#include <vector>

#include "proctex/noise/detail/basis_params.h"
#include "proctex/noise/detail/fractal_step.h"
#include "proctex/noise/noise_spec.h"

namespace proctex::noise::detail {

inline constexpr int kMaxOctaves = 32;
inline constexpr std::size_t kBlock = 256;  // points per batched block (fits L1 with temporaries)

struct NoiseImpl {
  NoiseSpec spec;
  int dims = 3;
  BasisParams basis;                  // octave 0, and the basis when there is no fractal
  std::vector<BasisParams> octave;    // one per evaluated octave (whole ones plus a partial one)
  std::vector<OctaveFactors> factors;  // amplitude, frequency and weight of each octave
  int whole_octaves = 0;
  float partial_octave = 0.0f;        // weight of the last, partial octave (0: none)
  bool warped = false;
  BasisParams warp[4];                // gradient noise per warped axis
  std::vector<std::shared_ptr<const Lattice>> keep_alive;
};

}  // namespace proctex::noise::detail
