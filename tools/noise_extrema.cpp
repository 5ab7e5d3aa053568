// Computes the largest |value| that gradient and simplex noise can take in each dimension, over
// every possible assignment of gradients to lattice points (so the bound holds for every seed):
// at a point x the noise is sum_k w_k(x) g_k . d_k(x) with w_k >= 0, so it is largest when each
// corner's gradient maximises g . d_k independently. This tool maximises that envelope over the
// cell (dense grid, then refinement) and prints the constants of noise/detail/basis_params.h.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using Vec = std::vector<double>;

std::vector<Vec> gradient_set(int d) {
  std::vector<Vec> g;
  if (d == 1) {
    g = {{1.0}, {-1.0}};
  } else if (d == 2) {
    for (int k = 0; k < 8; ++k) g.push_back({std::cos(k * M_PI / 4), std::sin(k * M_PI / 4)});
  } else {
    // Edge directions of the d-cube: one zero component, the others +-1.
    for (int zero = 0; zero < d; ++zero) {
      for (int signs = 0; signs < (1 << (d - 1)); ++signs) {
        Vec v(static_cast<std::size_t>(d));
        int bit = 0;
        for (int a = 0; a < d; ++a) v[static_cast<std::size_t>(a)] = a == zero ? 0.0 : ((signs >> bit++) & 1) ? -1.0 : 1.0;
        g.push_back(v);
      }
    }
  }
  return g;
}

double best_dot(const std::vector<Vec>& set, const Vec& d) {
  double best = -1e300;
  for (const Vec& g : set) {
    double s = 0;
    for (std::size_t a = 0; a < d.size(); ++a) s += g[a] * d[a];
    best = std::max(best, s);
  }
  return best;
}

double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

double lattice_envelope(int dims, const std::vector<Vec>& set, const Vec& x) {
  double sum = 0;
  for (int k = 0; k < (1 << dims); ++k) {
    Vec d(static_cast<std::size_t>(dims));
    double w = 1;
    for (int a = 0; a < dims; ++a) {
      const bool hi = (k >> a) & 1;
      const double xa = x[static_cast<std::size_t>(a)];
      d[static_cast<std::size_t>(a)] = hi ? xa - 1 : xa;
      w *= hi ? fade(xa) : 1 - fade(xa);
    }
    sum += w * std::max(0.0, best_dot(set, d)) ;
  }
  return sum;
}

double simplex_envelope(int dims, const std::vector<Vec>& set, const Vec& p) {
  const double n1 = dims + 1;
  const double F = (std::sqrt(n1) - 1) / dims, G = (1 - 1 / std::sqrt(n1)) / dims;
  double s = 0;
  for (double v : p) s += v;
  Vec cell(p.size()), x0(p.size());
  double cs = 0;
  for (std::size_t a = 0; a < p.size(); ++a) cs += cell[a] = std::floor(p[a] + s * F);
  for (std::size_t a = 0; a < p.size(); ++a) x0[a] = p[a] - (cell[a] - cs * G);
  std::vector<int> rank(p.size());
  for (std::size_t a = 0; a < p.size(); ++a) {
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (b != a && (x0[b] > x0[a] || (x0[b] == x0[a] && b < a))) rank[a]++;
    }
  }
  double sum = 0;
  for (int m = 0; m <= dims; ++m) {
    Vec d(p.size());
    double r2 = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      d[a] = x0[a] - (rank[a] < m ? 1 : 0) + m * G;
      r2 += d[a] * d[a];
    }
    const double t = std::max(0.0, 0.5 - r2);
    sum += t * t * t * t * std::max(0.0, best_dot(set, d));
  }
  return sum;
}

template <class F>
double maximise(int dims, F envelope) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double best = 0;
  Vec arg(static_cast<std::size_t>(dims));
  for (int i = 0; i < 400000; ++i) {
    Vec x(static_cast<std::size_t>(dims));
    for (double& c : x) c = u(rng) * 2.0;
    const double v = envelope(x);
    if (v > best) best = v, arg = x;
  }
  // Coordinate refinement around the best sample.
  for (double step = 0.01; step > 1e-9; step *= 0.7) {
    for (int a = 0; a < dims; ++a) {
      for (double dir : {-1.0, 1.0}) {
        Vec x = arg;
        x[static_cast<std::size_t>(a)] += dir * step;
        const double v = envelope(x);
        if (v > best) best = v, arg = x;
      }
    }
  }
  return best;
}

}  // namespace

int main() {
  for (int d = 1; d <= 4; ++d) {
    auto set = gradient_set(d);
    std::printf("gradient %dD max %.9f\n", d, maximise(d, [&](const Vec& x) {
                  Vec f(x.size());
                  for (std::size_t a = 0; a < x.size(); ++a) f[a] = x[a] - std::floor(x[a]);
                  return lattice_envelope(d, set, f);
                }));
  }
  for (int d = 2; d <= 4; ++d) {
    auto set = gradient_set(d);
    std::printf("simplex %dD max %.9f\n", d,
                maximise(d, [&](const Vec& x) { return simplex_envelope(d, set, x); }));
  }
}
