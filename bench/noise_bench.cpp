// Throughput of proctex's noises against libnoise on the same points, single-threaded unless a
// benchmark says otherwise. Run through bench/run, which prints the ratios.
#include <benchmark/benchmark.h>
#include <noise.h>

#include <random>
#include <vector>

#include "proctex/base/cpu.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/sampling.h"

namespace {

constexpr std::size_t kPoints = 1 << 16;

struct Points {
  std::vector<float> c[4];
  std::vector<double> aos;  // x y z for libnoise
  explicit Points(std::size_t n) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-100.0f, 100.0f);
    for (auto& axis : c) axis.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (auto& axis : c) axis[i] = u(rng);
      for (int a = 0; a < 3; ++a) aos.push_back(c[a][i]);
    }
  }
  const float* const* coords() const {
    static const float* p[4];
    for (int a = 0; a < 4; ++a) p[a] = c[a].data();
    return p;
  }
};

const Points& points() {
  static const Points p(kPoints);
  return p;
}

void report(benchmark::State& state, std::size_t per_iteration) {
  state.counters["Mpoints/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(per_iteration) / 1e6,
      benchmark::Counter::kIsRate);
}

void BM_libnoise_GradientCoherentNoise3D(benchmark::State& state) {
  const auto& p = points().aos;
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t i = 0; i < kPoints; ++i) {
      sum += noise::GradientCoherentNoise3D(p[3 * i], p[3 * i + 1], p[3 * i + 2], 0,
                                            noise::QUALITY_BEST);
    }
    benchmark::DoNotOptimize(sum);
  }
  report(state, kPoints);
}
BENCHMARK(BM_libnoise_GradientCoherentNoise3D);

void BM_libnoise_Perlin6(benchmark::State& state) {
  noise::module::Perlin perlin;
  perlin.SetOctaveCount(6);
  perlin.SetNoiseQuality(noise::QUALITY_BEST);
  const auto& p = points().aos;
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t i = 0; i < kPoints; ++i) sum += perlin.GetValue(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    benchmark::DoNotOptimize(sum);
  }
  report(state, kPoints);
}
BENCHMARK(BM_libnoise_Perlin6);

using proctex::noise::Basis;
using proctex::noise::Fractal;

proctex::noise::NoiseSpec spec_for(Basis basis, Fractal fractal) {
  proctex::noise::NoiseSpec spec;
  spec.basis.basis = basis;
  spec.fractal.kind = fractal;
  spec.fractal.octaves = 6;
  return spec;
}

// Args: basis, dims, fractal, gradient (0/1), isa (-1: the best).
void BM_proctex(benchmark::State& state) {
  const auto basis = static_cast<Basis>(state.range(0));
  const int dims = static_cast<int>(state.range(1));
  const auto fractal = static_cast<Fractal>(state.range(2));
  const bool gradient = state.range(3) != 0;
  const proctex::Isa wanted = state.range(4) < 0 ? proctex::detect_isa()
                                                 : static_cast<proctex::Isa>(state.range(4));
  const proctex::Isa isa = proctex::set_active_isa(wanted);
  const proctex::noise::Noise n(spec_for(basis, fractal), dims);
  std::vector<float> out(kPoints), g[4];
  float* gp[4];
  for (int a = 0; a < 4; ++a) {
    g[a].resize(kPoints);
    gp[a] = g[a].data();
  }
  for (auto _ : state) {
    n.evaluate(kPoints, points().coords(), out.data(), gradient ? gp : nullptr);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(std::string(proctex::noise::basis_name(basis)) + " " + std::to_string(dims) +
                 "D " + std::string(proctex::noise::fractal_name(fractal)) +
                 (gradient ? " +grad " : " ") + std::string(proctex::isa_name(isa)));
  proctex::set_active_isa(proctex::detect_isa());
  report(state, kPoints);
}

void proctex_args(benchmark::internal::Benchmark* b) {
  const int gradient = static_cast<int>(Basis::Gradient);
  // The headline cases: 3D gradient noise and 6-octave fBm, on every instruction set.
  for (int isa : {0, 1, 2}) {
    b->Args({gradient, 3, static_cast<int>(Fractal::None), 0, isa});
    b->Args({gradient, 3, static_cast<int>(Fractal::Fbm), 0, isa});
  }
  b->Args({gradient, 3, static_cast<int>(Fractal::None), 1, -1});
  // Every basis in 2D, 3D and 4D on the best instruction set.
  for (int basis = 0; basis <= static_cast<int>(Basis::Cellular); ++basis) {
    for (int dims = 2; dims <= 4; ++dims) b->Args({basis, dims, 0, 0, -1});
  }
}
BENCHMARK(BM_proctex)->Apply(proctex_args);

// Threads: 2^20 points of 6-octave fBm through evaluate_parallel.
void BM_proctex_threads(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const std::size_t n = 1 << 20;
  static const Points big(n);
  const proctex::noise::Noise noise(spec_for(Basis::Gradient, Fractal::Fbm), 3);
  std::vector<float> out(n);
  for (auto _ : state) {
    noise.evaluate_parallel(n, big.coords(), out.data(), nullptr, threads);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel("gradient 3D fbm, " + std::to_string(threads) + " threads");
  report(state, n);
}
BENCHMARK(BM_proctex_threads)->Arg(1)->Arg(2)->UseRealTime();

// A 1024x1024 slice of 3D gradient noise through noise::sample_slice, the C++ side of
// proctex.noise.grid((1, 1024, 1024), frequency=8) (bench/python/run compares the two).
void BM_slice_1024(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const proctex::noise::Noise noise(spec_for(Basis::Gradient, Fractal::None), 3);
  proctex::noise::Slice slice;
  slice.width = slice.height = 1024;
  slice.step = 8.0 / 1024;
  slice.origin[2] = 0.5 * slice.step;
  std::vector<float> out(1024 * 1024);
  for (auto _ : state) {
    proctex::noise::sample_slice_into(noise, slice, threads, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel("gradient 3D slice 1024x1024, " + std::to_string(threads) + " threads");
  report(state, out.size());
}
BENCHMARK(BM_slice_1024)->Arg(1)->Arg(0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
