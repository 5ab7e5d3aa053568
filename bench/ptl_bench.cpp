// PTL through the VM against the same textures written by hand in C++ on the noise library, on
// the same points, single-threaded; and baking 2048x2048 marble on two threads. Run through
// bench/run, which prints the ratios.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "proctex/noise/building_blocks.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/spline.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/batch_executor.h"
#include "proctex/vm/parameter_values.h"

namespace {

constexpr int kSide = 256;  // points on a kSide x kSide grid over [0, 1]^2, z = 0
constexpr std::size_t kPoints = static_cast<std::size_t>(kSide) * kSide;

struct Grid {
  std::vector<float> x, y, z;
  Grid() : x(kPoints), y(kPoints), z(kPoints, 0.0f) {
    const float side = static_cast<float>(kSide);
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) {
        x[j * kSide + i] = (static_cast<float>(i) + 0.5f) / side;
        y[j * kSide + i] = 1.0f - (static_cast<float>(j) + 0.5f) / side;
      }
  }
};

const Grid& grid() {
  static const Grid g;
  return g;
}

struct Colors {
  std::vector<float> r = std::vector<float>(kPoints), g = std::vector<float>(kPoints),
                     b = std::vector<float>(kPoints), a = std::vector<float>(kPoints);
};

void report(benchmark::State& state, std::size_t per_iteration) {
  state.counters["Mpoints/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(per_iteration) / 1e6,
      benchmark::Counter::kIsRate);
}

std::shared_ptr<const proctex::texture::Texture> load(const std::string& name) {
  const auto result = proctex::texture::Texture::load(std::string(PROCTEX_EXAMPLES_DIR) + "/" + name);
  if (!result.texture) throw std::runtime_error(result.formatted());
  return result.texture;
}

void run_ptl(benchmark::State& state, const std::string& file,
             std::initializer_list<std::pair<const char*, std::vector<double>>> settings) {
  const auto texture = load(file);
  proctex::vm::ParameterValues parameters(texture->executable());
  for (const auto& [name, values] : settings) parameters.set(name, values);
  proctex::vm::BatchExecutor executor(texture->executable(), parameters);
  const Grid& g = grid();
  Colors out;
  proctex::vm::ShadingBatch batch;
  batch.count = kPoints;
  batch.P[0] = g.x.data();
  batch.P[1] = g.y.data();
  batch.P[2] = g.z.data();
  batch.uv[0] = g.x.data();
  batch.uv[1] = g.y.data();
  proctex::vm::OutputBatch output;
  output.color[0] = out.r.data();
  output.color[1] = out.g.data();
  output.color[2] = out.b.data();
  output.color[3] = out.a.data();
  for (auto _ : state) {
    executor.run(batch, output);
    benchmark::DoNotOptimize(out.r.data());
  }
  report(state, kPoints);
}

// ---- marble.ptl by hand: turbulence, sin, sqrt, a colour spline
void BM_marble_cpp(benchmark::State& state) {
  proctex::noise::NoiseSpec spec;
  spec.fractal.kind = proctex::noise::Fractal::Turbulence;
  spec.fractal.octaves = 6.0f;
  const proctex::noise::Noise turbulence(spec, 3);
  const float frequency = 3.0f, amplitude = 0.9f, scale = 3.0f;
  const proctex::noise::Colour stone{0.93f, 0.91f, 0.87f}, vein{0.25f, 0.22f, 0.28f};
  proctex::noise::Colour middle;
  for (int c = 0; c < 3; ++c) middle[c] = vein[c] * 0.4f + stone[c] * 0.6f;
  const std::vector<proctex::noise::Colour> knots{vein, vein, middle, stone, stone};
  const Grid& g = grid();
  std::vector<float> sx(kPoints), sy(kPoints), sz(kPoints), t(kPoints), v(kPoints);
  Colors out;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPoints; ++i) {
      sx[i] = g.x[i] * scale;
      sy[i] = g.y[i] * scale;
      sz[i] = g.z[i] * scale;
    }
    const float* coords[3] = {sx.data(), sy.data(), sz.data()};
    turbulence.evaluate(kPoints, coords, t.data());
    for (std::size_t i = 0; i < kPoints; ++i)
      v[i] = std::sqrt(std::abs(std::sin(3.14159265f * frequency * (g.x[i] + amplitude * t[i]))));
    proctex::noise::spline(v.data(), kPoints, knots, out.r.data(), out.g.data(), out.b.data());
    benchmark::DoNotOptimize(out.r.data());
  }
  report(state, kPoints);
}
BENCHMARK(BM_marble_cpp);

void BM_marble_ptl(benchmark::State& state) { run_ptl(state, "marble.ptl", {}); }
BENCHMARK(BM_marble_ptl);

// ---- brick.ptl by hand
void BM_brick_cpp(benchmark::State& state) {
  const float brick[3] = {0.6f, 0.2f, 0.1f}, mortar[3] = {0.8f, 0.8f, 0.75f};
  const float size[2] = {0.3f, 0.15f}, pct[2] = {0.9f, 0.85f};
  const Grid& g = grid();
  Colors out;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPoints; ++i) {
      float px = g.x[i] / size[0], py = g.y[i] / size[1];
      if (py * 0.5f - std::floor(py * 0.5f) > 0.5f) px += 0.5f;
      px -= std::floor(px);
      py -= std::floor(py);
      const float use = proctex::noise::step(px, pct[0]) * proctex::noise::step(py, pct[1]);
      out.r[i] = proctex::noise::mix(mortar[0], brick[0], use);
      out.g[i] = proctex::noise::mix(mortar[1], brick[1], use);
      out.b[i] = proctex::noise::mix(mortar[2], brick[2], use);
      out.a[i] = 1.0f;
    }
    benchmark::DoNotOptimize(out.r.data());
  }
  report(state, kPoints);
}
BENCHMARK(BM_brick_cpp);

void BM_brick_ptl(benchmark::State& state) {
  run_ptl(state, "brick.ptl",
          {{"BrickColor", {0.6, 0.2, 0.1}}, {"MortarColor", {0.8, 0.8, 0.75}},
           {"BrickSize", {0.3, 0.15}}, {"BrickPct", {0.9, 0.85}}});
}
BENCHMARK(BM_brick_ptl);

// ---- wood.ptl by hand
void BM_wood_cpp(benchmark::State& state) {
  const proctex::noise::Noise noise(proctex::noise::NoiseSpec{}, 3);
  const float center[3] = {0.5f, 0.3f, 0.0f};
  const float ring_scale = 24.0f, warp = 0.7f, warp_frequency = 3.0f;
  const proctex::noise::Colour early{0.74f, 0.5f, 0.27f}, late{0.42f, 0.22f, 0.09f};
  proctex::noise::Colour early95, early90;
  for (int c = 0; c < 3; ++c) {
    early95[c] = early[c] * 0.95f;
    early90[c] = early[c] * 0.9f;
  }
  const std::vector<proctex::noise::Colour> knots{early, early, early95, late, late, early90, early};
  const Grid& g = grid();
  std::vector<float> px(kPoints), py(kPoints), pz(kPoints), a(kPoints), b(kPoints), c(kPoints),
      n(kPoints), grain(kPoints), ring(kPoints);
  Colors out;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPoints; ++i) {
      px[i] = g.x[i] - center[0];
      py[i] = g.y[i] - center[1];
      pz[i] = g.z[i] - center[2];
      a[i] = px[i] * warp_frequency;
      b[i] = py[i] * warp_frequency;
      c[i] = pz[i] * warp_frequency;
    }
    const float* coords[3] = {a.data(), b.data(), c.data()};
    noise.evaluate(kPoints, coords, n.data());
    for (std::size_t i = 0; i < kPoints; ++i) {
      const float f = ring_scale * (px[i] * px[i] + py[i] * py[i]) + warp * n[i];
      ring[i] = proctex::noise::mod(f, 1.0f);
      a[i] = px[i] * 120.0f;
      b[i] = py[i] * 120.0f;
      c[i] = pz[i] * 4.0f;
    }
    noise.evaluate(kPoints, coords, grain.data());
    proctex::noise::spline(ring.data(), kPoints, knots, out.r.data(), out.g.data(), out.b.data());
    for (std::size_t i = 0; i < kPoints; ++i) {
      const float shade = 0.92f + 0.08f * grain[i];
      out.r[i] *= shade;
      out.g[i] *= shade;
      out.b[i] *= shade;
    }
    benchmark::DoNotOptimize(out.r.data());
  }
  report(state, kPoints);
}
BENCHMARK(BM_wood_cpp);

void BM_wood_ptl(benchmark::State& state) { run_ptl(state, "wood.ptl", {}); }
BENCHMARK(BM_wood_ptl);

// ---- baking 2048x2048 marble on two threads (quads, so derivatives work)
void BM_bake_marble_2048_2threads(benchmark::State& state) {
  const auto texture = load("marble.ptl");
  const proctex::vm::ParameterValues parameters(texture->executable());
  proctex::texture::BakeOptions options;
  options.width = options.height = 2048;
  options.threads = 2;
  // The image is reused, as a viewer or renderer reuses its frame buffer: the first touch of a
  // fresh 64 MB buffer (page faults) is not the texture's cost.
  proctex::image::Image image;
  proctex::texture::bake_into(*texture, parameters, options, image);  // faults the buffer in
  for (auto _ : state) {
    proctex::texture::bake_into(*texture, parameters, options, image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["Mpixels/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 2048.0 * 2048.0 / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_bake_marble_2048_2threads)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- compiling: every texture of the library, source to executable, per iteration
void BM_compile_library(benchmark::State& state) {
  std::vector<std::pair<std::string, std::string>> sources;
  for (const auto& entry : std::filesystem::directory_iterator(PROCTEX_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".ptl") continue;
    std::ifstream file(entry.path());
    std::ostringstream text;
    text << file.rdbuf();
    sources.emplace_back(entry.path().filename().string(), text.str());
  }
  for (auto _ : state) {
    for (const auto& [name, source] : sources) {
      const auto result = proctex::texture::Texture::compile(source, name);
      if (!result.texture) state.SkipWithError(name.c_str());
      benchmark::DoNotOptimize(result.texture.get());
    }
  }
  // Seconds per texture (printed with an SI prefix: "170u" is 0.17 ms).
  state.counters["time/texture"] = benchmark::Counter(
      static_cast<double>(sources.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_compile_library)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
