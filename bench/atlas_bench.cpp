// Baking marble into a mesh's UV atlas against baking it over a plain grid of the same size, in
// the same run, interleaved: 2048x2048 texels, on 1 and 2 threads. The mesh is a 100,000-triangle UV sphere
// made here (250 segments, 201 rings; its atlas fills the square but for the poles' teeth). Run
// through bench/run, which prints the ratio atlas / grid (the goal: at most 1.5).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <string>

#include "proctex/mesh/mesh.h"
#include "proctex/texture/atlas.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace {

constexpr int kSize = 2048;

std::shared_ptr<const proctex::texture::Texture> marble() {
  static const auto texture = [] {
    const auto result =
        proctex::texture::Texture::load(std::string(PROCTEX_EXAMPLES_DIR) + "/marble.ptl");
    if (!result.texture) throw std::runtime_error(result.formatted());
    return result.texture;
  }();
  return texture;
}

// A unit sphere, uv = (longitude, latitude); each pole is one triangle per segment whose pole
// corner sits at the segment's middle u.
proctex::mesh::TriangleMesh uv_sphere(int segments, int rings) {
  proctex::mesh::TriangleMesh m;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const float v = 1.0f - static_cast<float>(r) / static_cast<float>(rings);
      float u = static_cast<float>(s) / static_cast<float>(segments);
      if (r == 0 || r == rings) u = (static_cast<float>(s) + 0.5f) / static_cast<float>(segments);
      const float theta = pi * (1.0f - v), phi = 2.0f * pi * u;
      const proctex::Vec3f p{{std::sin(theta) * std::cos(phi), std::cos(theta),
                              -std::sin(theta) * std::sin(phi)}};
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.uv.push_back({{u, v}});
    }
  const auto index = [&](int r, int s) {
    return static_cast<std::uint32_t>(r * (segments + 1) + s);
  };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (r != 0) m.triangles.push_back({index(r, s), index(r + 1, s), index(r, s + 1)});
      if (r != rings - 1)
        m.triangles.push_back({index(r, s + 1), index(r + 1, s), index(r + 1, s + 1)});
    }
  return m;
}

// Each iteration bakes the grid, then the atlas, timing each: on a shared machine, load that
// comes and goes then falls on both alike, and the ratio of the sums is what is compared.
// Both reuse their output, as bench/ptl_bench's bake does: the first touch of a fresh 64 MB
// image (page faults) is not what is compared.
void BM_atlas_vs_grid_marble_2048(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const auto texture = marble();
  const proctex::vm::ParameterValues parameters(texture->executable());
  static const proctex::mesh::TriangleMesh sphere = uv_sphere(250, 201);
  const int threads = static_cast<int>(state.range(0));
  proctex::texture::BakeOptions grid_options;
  grid_options.width = grid_options.height = kSize;
  grid_options.threads = threads;
  proctex::texture::AtlasOptions atlas_options;
  atlas_options.width = atlas_options.height = kSize;
  atlas_options.threads = threads;
  proctex::image::Image image;
  proctex::texture::AtlasImage atlas;
  proctex::texture::bake_into(*texture, parameters, grid_options, image);
  proctex::texture::bake_atlas_into(*texture, parameters, sphere, atlas_options, atlas);
  double grid_seconds = 0.0, atlas_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    proctex::texture::bake_into(*texture, parameters, grid_options, image);
    const auto t1 = Clock::now();
    proctex::texture::bake_atlas_into(*texture, parameters, sphere, atlas_options, atlas);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(image.pixels.data());
    benchmark::DoNotOptimize(atlas.image.pixels.data());
    const double grid = std::chrono::duration<double>(t1 - t0).count();
    const double atlas_time = std::chrono::duration<double>(t2 - t1).count();
    grid_seconds += grid;
    atlas_seconds += atlas_time;
    state.SetIterationTime(grid + atlas_time);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["grid_ms"] = grid_seconds / iterations * 1e3;
  state.counters["atlas_ms"] = atlas_seconds / iterations * 1e3;
  state.counters["atlas/grid"] = atlas_seconds / grid_seconds;
  state.counters["triangles"] = static_cast<double>(sphere.triangles.size());
  state.counters["covered"] = static_cast<double>(atlas.covered_texels) / (kSize * kSize);
}
BENCHMARK(BM_atlas_vs_grid_marble_2048)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();

}  // namespace

BENCHMARK_MAIN();
