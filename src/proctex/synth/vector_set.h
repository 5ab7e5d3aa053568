#pragma once
// A set of equal-length float vectors (neighbourhoods), stored row by row, and its principal
// axes. The searches and the score work on these.
#include <cstddef>
#include <vector>

namespace proctex::synth {

struct VectorSet {
  int dims = 0;
  std::vector<float> data;  // size() * dims floats

  std::size_t size() const { return dims == 0 ? 0 : data.size() / static_cast<std::size_t>(dims); }
  const float* row(std::size_t i) const { return data.data() + i * static_cast<std::size_t>(dims); }
  float* row(std::size_t i) { return data.data() + i * static_cast<std::size_t>(dims); }
};

// Squared Euclidean distance of two dims-long vectors.
float distance2(const float* a, const float* b, int dims);

// Principal component analysis: the mean and the orthonormal axes, by decreasing variance.
struct Pca {
  int dims = 0;
  std::vector<float> mean;      // dims
  std::vector<float> axes;      // dims x dims, row k is the k-th axis
  std::vector<float> variance;  // dims, decreasing

  // The first `keep` coordinates of (v - mean) along the axes.
  void project(const float* v, float* out, int keep) const;
  // The least number of axes that hold `share` (0..1] of the total variance.
  int axes_for(double share) const;
};

// From the vectors' covariance (in double precision). Uses at most `sample` vectors, spread
// evenly through the set, so the cost does not grow with huge exemplars.
Pca principal_axes(const VectorSet& set, std::size_t sample = 65536);

// Every vector projected onto the first `keep` axes.
VectorSet project_all(const VectorSet& set, const Pca& pca, int keep);

}  // namespace proctex::synth
