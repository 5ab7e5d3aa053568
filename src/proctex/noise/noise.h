#pragma once
// The noise library's main interface: compile a NoiseSpec for a number of dimensions, then
// evaluate it at one point (the scalar reference) or over arrays of points (the batched kernels,
// which give the same bits). Either can also return the analytic gradient (the seed's DNoise).
#include <cstddef>
#include <memory>
#include <string>

#include "proctex/noise/noise_spec.h"

namespace proctex::noise {

namespace detail {
struct NoiseImpl;
}

// A closed interval that contains every value the noise can return.
struct Range {
  float lo;
  float hi;
};

class Noise {
 public:
  // Throws UserError when the spec is impossible (simplex in 1D, a non-integer lacunarity for a
  // periodic fractal, more than 32 octaves, a jitter outside [0, 1], ...), naming the field.
  Noise(const NoiseSpec& spec, int dims);

  int dims() const;
  const NoiseSpec& spec() const;

  // Scalar reference. p has dims() coordinates; gradient, when given, receives dims() values.
  float evaluate(const float* p, float* gradient = nullptr) const;

  // Batched: coords[a][i] is coordinate a of point i (structure of arrays); out[i] receives the
  // value and gradient[a][i], when gradient is not null, the derivative along axis a. Runs on the
  // calling thread with the instruction set chosen by proctex::active_isa().
  void evaluate(std::size_t count, const float* const* coords, float* out,
                float* const* gradient = nullptr) const;

  // As above, split over up to `threads` threads (0: all); the same bits with any thread count.
  void evaluate_parallel(std::size_t count, const float* const* coords, float* out,
                         float* const* gradient, int threads) const;

  // A range that contains every value (see range.cpp for how it is derived).
  Range range() const;

 private:
  std::shared_ptr<const detail::NoiseImpl> impl_;
};

// Ken Perlin's improved noise at (x, y, z): 3D gradient noise with seed 0.
float perlin_noise(float x, float y, float z);

}  // namespace proctex::noise
