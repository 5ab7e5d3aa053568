#include "proctex/surface/laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>

#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

using testing::relaxed_cells;

std::vector<double> apply(const CellGraph& g, const std::vector<float>& w, const std::vector<double>& c) {
  std::vector<double> out(g.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k)
      out[i] += w[k] * (c[g.neighbours[k]] - c[i]);
  return out;
}

TEST(Laplacian, FiniteVolumesOfALinearFunctionVanishInsideAFlatPatch) {
  const SurfaceMesh s = prepare_surface(testing::sheet(10, 1.0f), "sheet");
  const CellGraph g = relaxed_cells(s, 1200);
  const std::vector<float> w = laplacian_weights(g, LaplacianKind::FiniteVolume, g.spacing);
  std::vector<double> f(g.size()), ref(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3f p = g.sites[i].position;
    f[i] = 3.0 * p[0] - 2.0 * p[1] + 0.5;
  }
  const std::vector<double> lap = apply(g, w, f);
  // Against the size of one neighbour's term, |grad f| d w ~ 3.6 / spacing.
  double worst = 0.0;
  int inside = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3f p = g.sites[i].position;
    if (std::min({p[0], p[1], 1.0f - p[0], 1.0f - p[1]}) < 3.0f * g.spacing) continue;
    ++inside;
    worst = std::max(worst, std::fabs(lap[i]) * g.spacing / 3.6);
  }
  EXPECT_GT(inside, 600);
  EXPECT_LT(worst, 1e-3);
}

// The eigenvalues of -lap on the unit sphere: l (l + 1) with multiplicity 2l + 1.
void expect_sphere_spectrum(LaplacianKind kind, double tolerance) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(32, 64), "sphere");
  const CellGraph g = relaxed_cells(s, 900);
  // Weights in the sphere's own units (h = the cell spacing: lengths as they are).
  const std::vector<float> w = laplacian_weights(g, kind, g.spacing);
  const auto n = static_cast<Eigen::Index>(g.size());
  // -lap = M^-1 K with K symmetric for fv (M = areas) and M = 1 for turk; solve the symmetric
  // form M^-1/2 K M^-1/2.
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> mass(g.size(), 1.0);
  if (kind == LaplacianKind::FiniteVolume)
    for (std::size_t i = 0; i < g.size(); ++i) mass[i] = finite_volume_area(g, i) / (g.spacing * g.spacing);
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::uint32_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      const double wij = w[e] * mass[i];
      const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(g.neighbours[e]);
      k(a, b) -= wij / std::sqrt(mass[i] * mass[g.neighbours[e]]);
      k(a, a) += wij / mass[i];
    }
  k = 0.5 * (k + k.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd values = solver.eigenvalues();
  EXPECT_NEAR(values[0], 0.0, 1e-6);
  int index = 1;
  for (int l = 1; l <= 3; ++l)
    for (int m = 0; m < 2 * l + 1; ++m, ++index)
      EXPECT_NEAR(values[index] / (l * (l + 1)), 1.0, tolerance) << "l = " << l << ", eigenvalue " << index;
}

TEST(Laplacian, SlowFiniteVolumeSpectrumOnTheSphere) { expect_sphere_spectrum(LaplacianKind::FiniteVolume, 0.03); }
TEST(Laplacian, SlowTurkSpectrumOnTheSphere) { expect_sphere_spectrum(LaplacianKind::Turk, 0.1); }

// Explicit diffusion steps conserve the total: sum C for turk, sum A C for fv.
void expect_conserves(const SurfaceMesh& s, LaplacianKind kind) {
  const CellGraph g = relaxed_cells(s, 1000);
  const std::vector<float> w = laplacian_weights(g, kind, 1.0f);
  std::vector<double> c(g.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); i += 7) c[i] = 1.0;
  auto total = [&] {
    double t = 0.0;
    for (std::size_t i = 0; i < g.size(); ++i)
      t += (kind == LaplacianKind::FiniteVolume ? finite_volume_area(g, i) : 1.0) * c[i];
    return t;
  };
  const double before = total();
  for (int step = 0; step < 200; ++step) {
    const std::vector<double> lap = apply(g, w, c);
    for (std::size_t i = 0; i < g.size(); ++i) c[i] += 0.05 * lap[i];
  }
  EXPECT_NEAR(total() / before, 1.0, 1e-7);  // float weights, double values
  const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
  EXPECT_LT(*hi - *lo, 0.5);  // and it spread
}

TEST(Laplacian, DiffusionConservesMassOnClosedMeshesAndWithHoles) {
  const SurfaceMesh sphere = prepare_surface(testing::uv_sphere(16, 32), "sphere");
  const SurfaceMesh holed = prepare_surface(testing::sheet(12, 1.0f, 0.0f, true), "holed");
  for (LaplacianKind kind : {LaplacianKind::Turk, LaplacianKind::FiniteVolume}) {
    expect_conserves(sphere, kind);
    expect_conserves(holed, kind);
  }
}

}  // namespace
}  // namespace proctex::surface
