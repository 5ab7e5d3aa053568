// proctex's batched noise against FastNoise2 (../shared/anchors/fastnoise2, built by
// ../shared/tools/build-fastnoise2) on the same 2^16 random points in [-100, 100]^D, one thread,
// each library on the best instruction set of this CPU, proctex with its default seed. Built only
// with -DPROCTEX_FASTNOISE2_ROOT=PREFIX; bench/run prints fastnoise2_report.py's table of it.
#include <FastNoise/FastNoise.h>
#include <benchmark/benchmark.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "proctex/noise/noise.h"

namespace {

constexpr std::size_t kPoints = 1 << 16;

struct Points {
  std::vector<float> axis[4];
  Points() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-100.0f, 100.0f);
    for (auto& a : axis) a.resize(kPoints);
    for (std::size_t i = 0; i < kPoints; ++i)
      for (auto& a : axis) a[i] = u(rng);
  }
};

const Points& points() {
  static const Points p;
  return p;
}

using proctex::noise::Basis;
using proctex::noise::Fractal;

// One row of the table: the same noise in both libraries (names without spaces: benchmark names).
struct Case {
  std::string name;  // "gradient", "simplex", "value", "fbm_gradient", "fbm_simplex", "cellular_f1"
  int dims;
  Basis basis;
  Fractal fractal;
  std::function<FastNoise::SmartNode<>()> fastnoise2;
};

template <class T>
FastNoise::SmartNode<> plain() {
  return FastNoise::New<T>(FastSIMD::FeatureSet::Max);
}

template <class T>
FastNoise::SmartNode<> fbm() {
  auto fractal = FastNoise::New<FastNoise::FractalFBm>(FastSIMD::FeatureSet::Max);
  fractal->SetSource(plain<T>());
  fractal->SetOctaveCount(6);
  fractal->SetLacunarity(2.0f);
  fractal->SetGain(0.5f);
  return fractal;
}

FastNoise::SmartNode<> cellular_f1() {
  auto cellular = FastNoise::New<FastNoise::CellularDistance>(FastSIMD::FeatureSet::Max);
  cellular->SetDistanceFunction(FastNoise::DistanceFunction::Euclidean);
  cellular->SetDistanceIndex0(0);
  cellular->SetReturnType(FastNoise::CellularDistance::ReturnType::Index0);
  return cellular;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (int d = 2; d <= 4; ++d) {
    out.push_back({"gradient", d, Basis::Gradient, Fractal::None, plain<FastNoise::Perlin>});
    out.push_back({"simplex", d, Basis::Simplex, Fractal::None, plain<FastNoise::Simplex>});
    out.push_back({"value", d, Basis::Value, Fractal::None, plain<FastNoise::Value>});
  }
  out.push_back({"fbm_gradient", 3, Basis::Gradient, Fractal::Fbm, fbm<FastNoise::Perlin>});
  out.push_back({"fbm_simplex", 3, Basis::Simplex, Fractal::Fbm, fbm<FastNoise::Simplex>});
  for (int d = 2; d <= 3; ++d)
    out.push_back({"cellular_f1", d, Basis::Cellular, Fractal::None, cellular_f1});
  return out;
}

void report(benchmark::State& state) {
  state.counters["Mpoints/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(kPoints) / 1e6, benchmark::Counter::kIsRate);
}

void run_fastnoise2(benchmark::State& state, const Case& c) {
  const auto node = c.fastnoise2();
  const auto& p = points().axis;
  std::vector<float> out(kPoints);
  const int n = static_cast<int>(kPoints);
  for (auto _ : state) {
    if (c.dims == 2) node->GenPositionArray2D(out.data(), n, p[0].data(), p[1].data(), 0, 0, 1337);
    if (c.dims == 3) node->GenPositionArray3D(out.data(), n, p[0].data(), p[1].data(), p[2].data(), 0, 0, 0, 1337);
    if (c.dims == 4)
      node->GenPositionArray4D(out.data(), n, p[0].data(), p[1].data(), p[2].data(), p[3].data(), 0, 0, 0, 0, 1337);
    benchmark::DoNotOptimize(out.data());
  }
  report(state);
}

void run_proctex(benchmark::State& state, const Case& c) {
  proctex::noise::NoiseSpec spec;
  spec.basis.basis = c.basis;
  spec.fractal.kind = c.fractal;
  spec.fractal.octaves = 6.0f;
  spec.fractal.lacunarity = 2.0f;
  spec.fractal.gain = 0.5f;
  const proctex::noise::Noise noise(spec, c.dims);
  const auto& p = points().axis;
  const float* coords[4] = {p[0].data(), p[1].data(), p[2].data(), p[3].data()};
  std::vector<float> out(kPoints);
  for (auto _ : state) {
    noise.evaluate(kPoints, coords, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  report(state);
}

// Registered alternately, so that each pair runs back to back.
const int registered = [] {
  for (const Case& c : cases()) {
    const std::string row = c.name + "/" + std::to_string(c.dims) + "D";
    benchmark::RegisterBenchmark(("proctex/" + row).c_str(), [c](benchmark::State& s) { run_proctex(s, c); });
    benchmark::RegisterBenchmark(("fastnoise2/" + row).c_str(), [c](benchmark::State& s) { run_fastnoise2(s, c); });
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
