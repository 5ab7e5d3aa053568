#include "proctex/surface/retile.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"
#include "proctex/base/transform.h"

namespace proctex::surface {

std::vector<std::array<std::uint32_t, 3>> retile_triangles(const CellGraph& g) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  auto adjacent = [&](std::uint32_t a, std::uint32_t b) {
    return std::binary_search(g.neighbours.begin() + g.offsets[a], g.neighbours.begin() + g.offsets[a + 1], b);
  };
  std::vector<std::pair<float, std::uint32_t>> ring;
  for (std::uint32_t i = 0; i < g.size(); ++i) {
    const Vec3f n = g.normals[i];
    const Vec3f seed = std::fabs(n[0]) < 0.6f ? vec3(1, 0, 0) : vec3(0, 1, 0);
    const Vec3f u = normalize(cross(n, seed)), v = cross(n, u);
    ring.clear();
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const Vec3f d = g.sites[g.neighbours[k]].position - g.sites[i].position;
      ring.push_back({std::atan2(dot(d, v), dot(d, u)), g.neighbours[k]});
    }
    std::sort(ring.begin(), ring.end());
    for (std::size_t k = 0; k < ring.size() && ring.size() >= 2; ++k) {
      const std::uint32_t j = ring[k].second, l = ring[(k + 1) % ring.size()].second;
      // Each triangle once: from its smallest cell; consecutive around i and adjacent.
      if (j == l || i > j || i > l || !adjacent(j, l)) continue;
      // Consecutive around i means counter-clockwise about n: (i, j, l) is wound that way,
      // unless the gap between j and l is more than half a turn (a rim).
      float gap = ring[(k + 1) % ring.size()].first - ring[k].first;
      if (gap < 0.0f) gap += 6.2831853f;
      if (gap >= 3.1415926f) continue;
      triangles.push_back({i, j, l});
    }
  }
  return triangles;
}

void write_mesh_ply(const std::filesystem::path& path, const std::vector<Vec3f>& positions,
                    const std::vector<Vec3f>& normals, const std::vector<std::uint8_t>& colors,
                    const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  static_assert(std::endian::native == std::endian::little, "PLY output assumes a little-endian host");
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment proctex\nelement vertex " << positions.size()
         << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (!normals.empty()) header << "property float nx\nproperty float ny\nproperty float nz\n";
  if (!colors.empty()) header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header << "element face " << triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body = header.str();
  auto put = [&](const void* p, std::size_t n) { body.append(static_cast<const char*>(p), n); };
  for (std::size_t i = 0; i < positions.size(); ++i) {
    put(positions[i].v.data(), 12);
    if (!normals.empty()) put(normals[i].v.data(), 12);
    if (!colors.empty()) put(colors.data() + 3 * i, 3);
  }
  for (const auto& t : triangles) {
    const std::uint8_t three = 3;
    put(&three, 1);
    for (std::uint32_t v : t) {
      const auto index = static_cast<std::int32_t>(v);
      put(&index, 4);
    }
  }
  write_file_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream file(temp, std::ios::binary);
    file.write(body.data(), static_cast<std::streamsize>(body.size()));
    if (!file) throw UserError(path.string() + ": cannot write the file");
  });
}

}  // namespace proctex::surface
