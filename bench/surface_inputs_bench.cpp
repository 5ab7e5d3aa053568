// The preprocessing behind the curvature and geodesic texture inputs on a mesh file
// (bench/surface_inputs/run gives it a 100k-triangle one): surface::vertex_curvature at scale 0
// and averaged over a radius, and surface::geodesic_distance from one and from eight sources.
// The median of 5 runs each, as JSON on stdout. Usage: surface_inputs_bench MESH
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/curvature.h"
#include "proctex/surface/geodesic.h"

namespace {

double median_seconds(const std::function<void()>& run) {
  std::vector<double> times;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    run();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: surface_inputs_bench MESH\n");
    return 2;
  }
  const proctex::mesh::TriangleMesh mesh = proctex::mesh::load_mesh(argv[1]);
  std::vector<proctex::Vec3f> eight;
  for (std::size_t i = 0; i < 8; ++i) eight.push_back(mesh.positions[i * mesh.positions.size() / 8]);
  const double curvature = median_seconds([&] { proctex::surface::vertex_curvature(mesh); });
  const double averaged = median_seconds([&] { proctex::surface::vertex_curvature(mesh, {.scale = 0.05f}); });
  const double one = median_seconds([&] { proctex::surface::geodesic_distance(mesh, {mesh.positions[0]}); });
  const double many = median_seconds([&] { proctex::surface::geodesic_distance(mesh, eight); });
  std::printf("{\"vertices\": %zu, \"triangles\": %zu, \"curvature_s\": %.4f, \"curvature_scale_0.05_s\": %.4f, "
              "\"geodesic_1_source_s\": %.4f, \"geodesic_8_sources_s\": %.4f}\n",
              mesh.positions.size(), mesh.triangles.size(), curvature, averaged, one, many);
  return 0;
}
