#include "proctex/synth/vector_set.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace proctex::synth {

float distance2(const float* a, const float* b, int dims) {
  float sum = 0.0f;
  for (int k = 0; k < dims; ++k) {
    const float d = a[k] - b[k];
    sum += d * d;
  }
  return sum;
}

void Pca::project(const float* v, float* out, int keep) const {
  for (int k = 0; k < keep; ++k) {
    const float* axis = &axes[static_cast<std::size_t>(k) * static_cast<std::size_t>(dims)];
    float sum = 0.0f;
    for (int j = 0; j < dims; ++j) sum += axis[j] * (v[j] - mean[j]);
    out[k] = sum;
  }
}

int Pca::axes_for(double share) const {
  double total = 0.0;
  for (float v : variance) total += std::max(0.0f, v);
  double running = 0.0;
  for (int k = 0; k < dims; ++k) {
    running += std::max(0.0f, variance[k]);
    if (running >= share * total) return k + 1;
  }
  return dims;
}

Pca principal_axes(const VectorSet& set, std::size_t sample) {
  const int d = set.dims;
  const std::size_t n = set.size();
  const std::size_t step = std::max<std::size_t>(1, n / std::max<std::size_t>(1, sample));
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(d);
  std::size_t used = 0;
  for (std::size_t i = 0; i < n; i += step, ++used)
    for (int k = 0; k < d; ++k) mean[k] += set.row(i)[k];
  mean /= static_cast<double>(std::max<std::size_t>(1, used));
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(d, d);
  Eigen::VectorXd centred(d);
  for (std::size_t i = 0; i < n; i += step) {
    for (int k = 0; k < d; ++k) centred[k] = set.row(i)[k] - mean[k];
    covariance.selfadjointView<Eigen::Lower>().rankUpdate(centred);
  }
  covariance = covariance.selfadjointView<Eigen::Lower>();
  covariance /= static_cast<double>(std::max<std::size_t>(1, used));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  Pca pca;
  pca.dims = d;
  pca.mean.assign(mean.data(), mean.data() + d);
  pca.axes.resize(static_cast<std::size_t>(d) * static_cast<std::size_t>(d));
  pca.variance.resize(static_cast<std::size_t>(d));
  // Eigen sorts eigenvalues increasing; the axes are wanted by decreasing variance.
  for (int k = 0; k < d; ++k) {
    const int source = d - 1 - k;
    pca.variance[static_cast<std::size_t>(k)] = static_cast<float>(solver.eigenvalues()[source]);
    for (int j = 0; j < d; ++j)
      pca.axes[static_cast<std::size_t>(k) * static_cast<std::size_t>(d) + static_cast<std::size_t>(j)] =
          static_cast<float>(solver.eigenvectors()(j, source));
  }
  return pca;
}

VectorSet project_all(const VectorSet& set, const Pca& pca, int keep) {
  VectorSet out;
  out.dims = keep;
  out.data.resize(set.size() * static_cast<std::size_t>(keep));
  for (std::size_t i = 0; i < set.size(); ++i) pca.project(set.row(i), out.row(i), keep);
  return out;
}

}  // namespace proctex::synth
