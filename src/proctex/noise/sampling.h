#pragma once
// Sampling a noise over a regular grid: the pixels of an image as a planar slice of noise space.
#include <cstddef>
#include <vector>

#include "proctex/noise/noise.h"

namespace proctex::noise {

// Pixel (i, j) of a width x height slice, j = 0 the top row, is the noise at
//   x = origin[0] + (i + 0.5) * step,  y = origin[1] + (height - j - 0.5) * step,
// and, for 3D and 4D noise, z = origin[2], w = origin[3]. 1D noise uses x only.
struct Slice {
  int width = 256;
  int height = 256;
  double origin[4] = {0, 0, 0, 0};
  double step = 1.0 / 32.0;
};

// Values of the slice, row by row; `threads` as in Noise::evaluate_parallel.
std::vector<float> sample_slice(const Noise& noise, const Slice& slice, int threads);
// The same into `out` (width * height floats), e.g. a NumPy array's memory.
void sample_slice_into(const Noise& noise, const Slice& slice, int threads, float* out);

struct ValueStats {
  double min = 0, max = 0, mean = 0, stddev = 0;
};

ValueStats value_stats(const float* values, std::size_t count);

}  // namespace proctex::noise
