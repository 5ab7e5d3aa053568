// The row kernels (detail/kernels.h), written as plain loops for the compiler to vectorise.
// Included by one source file per instruction set, each defining PROCTEX_ISA_NAMESPACE;
// everything here stays inside that namespace (scripts/check-kernel-symbols). The loops carry
// `#pragma GCC ivdep`: the solver never lets a row it writes overlap one it reads, and without
// the pragma GCC would need more run-time overlap checks than it allows and not vectorise.
#include "proctex/rd/detail/kernels.h"

namespace proctex::rd::detail::PROCTEX_ISA_NAMESPACE {
namespace {

// Local rather than std::max, whose out-of-line copy would be a weak symbol outside this
// namespace.
inline float at_least_zero(float v) { return v > 0.0f ? v : 0.0f; }

// The plain 5-point term at x: wx (C[x-1] + C[x+1] - 2C) + wy (C[y-1] + C[y+1] - 2C).
inline float plain(const float* u, const float* c, const float* d, float wx, float wy, int x) {
  const float two_c = c[x] + c[x];
  return wx * (c[x - 1] + c[x + 1] - two_c) + wy * (u[x] + d[x] - two_c);
}

// A species' diffusion term at x: worked out here (Fused) or read from the precomputed row.
template <bool Fused>
struct Term {
  const float* u;
  const float* c;
  const float* d;
  const float* lap;
  float wx, wy;
  Term(const ReactRow& r, int s)
      : u(r.up[s]), c(r.mid[s]), d(r.down[s]), lap(r.lap[s]), wx(r.w[s].wx), wy(r.w[s].wy) {}
  float operator()(int x) const {
    if constexpr (Fused)
      return plain(u, c, d, wx, wy, x);
    else
      return lap[x];
  }
};

void diffuse_plain(const DiffuseRow& r) {
  const float* u = r.up;
  const float* c = r.mid;
  const float* d = r.down;
  float* lap = r.lap;
  const float wx = r.w.wx, wy = r.w.wy, wd1 = r.w.wd1, wd2 = r.w.wd2;
  const int n = r.width;
  if (!r.w.diagonal()) {
#pragma GCC ivdep
    for (int x = 0; x < n; ++x) lap[x] = plain(u, c, d, wx, wy, x);
    return;
  }
#pragma GCC ivdep
  for (int x = 0; x < n; ++x) {
    const float two_c = c[x] + c[x];
    lap[x] = wx * (c[x - 1] + c[x + 1] - two_c) + wy * (u[x] + d[x] - two_c) +
             wd1 * (d[x + 1] + u[x - 1] - two_c) + wd2 * (u[x + 1] + d[x - 1] - two_c);
  }
}

// With a diffusion map m: each pair's weight is scaled by (m[i] + m[j]) / 2.
void diffuse_mapped(const DiffuseRow& r) {
  const float* u = r.up;
  const float* c = r.mid;
  const float* d = r.down;
  const float* mu = r.map_up;
  const float* mc = r.map_mid;
  const float* md = r.map_down;
  float* lap = r.lap;
  const float wx = 0.5f * r.w.wx, wy = 0.5f * r.w.wy;
  const float wd1 = 0.5f * r.w.wd1, wd2 = 0.5f * r.w.wd2;
  const int n = r.width;
#pragma GCC ivdep
  for (int x = 0; x < n; ++x) {
    const float m = mc[x], v = c[x];
    lap[x] = wx * ((m + mc[x - 1]) * (c[x - 1] - v) + (m + mc[x + 1]) * (c[x + 1] - v)) +
             wy * ((m + mu[x]) * (u[x] - v) + (m + md[x]) * (d[x] - v));
  }
  if (!r.w.diagonal()) return;
#pragma GCC ivdep
  for (int x = 0; x < n; ++x) {
    const float m = mc[x], v = c[x];
    lap[x] += wd1 * ((m + md[x + 1]) * (d[x + 1] - v) + (m + mu[x - 1]) * (u[x - 1] - v)) +
              wd2 * ((m + mu[x + 1]) * (u[x + 1] - v) + (m + md[x - 1]) * (d[x - 1] - v));
  }
}

void diffuse(const DiffuseRow& r) {
  if (r.map_mid)
    diffuse_mapped(r);
  else
    diffuse_plain(r);
}

// Turk (1991): da = s (alpha - a b) + Da lap(a), db = s (a b - b - beta) + Db lap(b), b >= 0.
template <bool Fused>
void turing_row(const ReactRow& r, const TuringConstants& k) {
  const float* a = r.mid[0];
  const float* b = r.mid[1];
  const float* beta = r.cell[0];
  float* oa = r.out[0];
  float* ob = r.out[1];
  const Term<Fused> la(r, 0), lb(r, 1);
  const float dt = r.dt, s = k.s, alpha = k.alpha;
  const int n = r.width;
#pragma GCC ivdep
  for (int x = 0; x < n; ++x) {
    const float ab = a[x] * b[x];
    oa[x] = a[x] + dt * (s * (alpha - ab) + la(x));
    ob[x] = at_least_zero(b[x] + dt * (s * (ab - b[x] - beta[x]) + lb(x)));
  }
}

// Meinhardt's five-chemical stripe model as Turk (1991) ran it:
//   da = rate f a^2 e / c - p1 a + D1 lap(a)      db = rate b^2 d / c - p1 b + D1 lap(b)
//   dc = rate (f a^2 e + b^2 d) - p2 c            dd = p3 (a - d) + D2 lap(d)
//   de = p3 (b - e) + D2 lap(e)
// f is the per-cell random factor; it disturbs only a's production, which breaks the symmetry
// between the two activators that stripes need. c does not diffuse.
template <bool Fused>
void meinhardt_row(const ReactRow& r, const MeinhardtConstants& k) {
  const float* a = r.mid[0];
  const float* b = r.mid[1];
  const float* c = r.mid[2];
  const float* d = r.mid[3];
  const float* e = r.mid[4];
  const float* factor = r.cell[0];
  float* oa = r.out[0];
  float* ob = r.out[1];
  float* oc = r.out[2];
  float* od = r.out[3];
  float* oe = r.out[4];
  const Term<Fused> la(r, 0), lb(r, 1), ld(r, 3), le(r, 4);
  const float dt = r.dt, p1 = k.p1, p2 = k.p2, p3 = k.p3, rate = k.rate;
  const int n = r.width;
#pragma GCC ivdep
  for (int x = 0; x < n; ++x) {
    const float ga = rate * factor[x] * a[x] * a[x] * e[x];
    const float gb = rate * b[x] * b[x] * d[x];
    const float inv_c = 1.0f / c[x];
    oa[x] = a[x] + dt * (ga * inv_c - p1 * a[x] + la(x));
    ob[x] = b[x] + dt * (gb * inv_c - p1 * b[x] + lb(x));
    oc[x] = c[x] + dt * (ga + gb - p2 * c[x]);
    od[x] = d[x] + dt * (p3 * (a[x] - d[x]) + ld(x));
    oe[x] = e[x] + dt * (p3 * (b[x] - e[x]) + le(x));
  }
}

// Pearson (1993): du = Du lap(u) - u v^2 + F (1 - u), dv = Dv lap(v) + u v^2 - (F + k) v.
template <bool Fused>
void gray_scott_row(const ReactRow& r, const GrayScottConstants& k) {
  const float* u = r.mid[0];
  const float* v = r.mid[1];
  float* ou = r.out[0];
  float* ov = r.out[1];
  const Term<Fused> lu(r, 0), lv(r, 1);
  const float dt = r.dt, feed = k.feed, decay = k.feed + k.kill;
  const int n = r.width;
#pragma GCC ivdep
  for (int x = 0; x < n; ++x) {
    const float uvv = u[x] * v[x] * v[x];
    ou[x] = u[x] + dt * (lu(x) - uvv + feed * (1.0f - u[x]));
    ov[x] = v[x] + dt * (lv(x) + uvv - decay * v[x]);
  }
}

void turing(const ReactRow& r, const TuringConstants& k) {
  r.fused ? turing_row<true>(r, k) : turing_row<false>(r, k);
}
void meinhardt(const ReactRow& r, const MeinhardtConstants& k) {
  r.fused ? meinhardt_row<true>(r, k) : meinhardt_row<false>(r, k);
}
void gray_scott(const ReactRow& r, const GrayScottConstants& k) {
  r.fused ? gray_scott_row<true>(r, k) : gray_scott_row<false>(r, k);
}

// Cells: S species (1 or 2) sharing the table, all neighbour planes of a cell summed in a
// register, in plane order from 0. The cost is the loads (the neighbour's index, its weight,
// then its value: about 1.5 cycles a term), not arithmetic: on this project's AMD EPYC, 100k
// cells ran at 145 Mcell-updates/s as scalar code, 132 with AVX-512 gathers and 98 with AVX2
// gathers (GCC's own vectorisation assembles vectors from scalar loads and was slower still).
// So every build runs it as scalar code, which also gives every build the same bits.
template <int S>
__attribute__((optimize("no-tree-vectorize"))) void diffuse_cells_rows(const DiffuseCells& d) {
  const std::uint32_t* __restrict nb = d.nb;
  const float* __restrict w = d.w;
  const float* v0 = d.values[0];
  const float* v1 = d.values[S - 1];
  const float* __restrict c0 = d.mid[0];
  const float* __restrict c1 = d.mid[S - 1];
  float* __restrict l0 = d.lap[0];
  float* __restrict l1 = d.lap[S - 1];
  const float r0 = d.rate[0], r1 = d.rate[S - 1];
  const std::size_t stride = d.stride;
  const int n = d.count, degree = d.degree;
  for (int i = 0; i < n; ++i) {
    float a0 = 0.0f, a1 = 0.0f;
    const float x0 = c0[i], x1 = c1[i];
    for (int k = 0; k < degree; ++k) {
      const std::size_t at = static_cast<std::size_t>(k) * stride + static_cast<std::size_t>(i);
      const float wk = w[at];
      a0 += wk * (v0[nb[at]] - x0);
      if constexpr (S == 2) a1 += wk * (v1[nb[at]] - x1);
    }
    l0[i] = r0 * a0;
    if constexpr (S == 2) l1[i] = r1 * a1;
  }
}

void diffuse_cells(const DiffuseCells& d) {
  d.species == 2 ? diffuse_cells_rows<2>(d) : diffuse_cells_rows<1>(d);
}

}  // namespace

const RowKernels& kernels() {
  static const RowKernels table{&diffuse, &turing, &meinhardt, &gray_scott, &diffuse_cells};
  return table;
}

}  // namespace proctex::rd::detail::PROCTEX_ISA_NAMESPACE
