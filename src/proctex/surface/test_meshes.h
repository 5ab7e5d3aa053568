#pragma once
// Generated meshes for the surface tests: shapes whose true geometry is known.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "proctex/base/transform.h"
#include "proctex/mesh/mesh.h"

namespace proctex::surface::testing {

// A unit icosphere-like sphere: a latitude-longitude grid projected to radius 1, uneven on
// purpose (its triangles shrink towards the poles, as real meshes are uneven).
inline mesh::TriangleMesh uv_sphere(int rings, int segments, float radius = 1.0f) {
  mesh::TriangleMesh m;
  m.positions.push_back(vec3(0, radius, 0));
  for (int r = 1; r < rings; ++r) {
    const float theta = std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      m.positions.push_back(vec3(radius * std::sin(theta) * std::cos(phi), radius * std::cos(theta),
                                 -radius * std::sin(theta) * std::sin(phi)));
    }
  }
  m.positions.push_back(vec3(0, -radius, 0));
  const auto ring = [&](int r, int s) {
    return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments));
  };
  const auto bottom = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      m.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
    m.triangles.push_back({ring(rings - 1, s), bottom, ring(rings - 1, s + 1)});
  }
  return m;
}

// An n x n grid of squares (two triangles each) over [0, size]^2 in the plane z = z0; with
// `hole`, the squares within the middle third are left out.
inline mesh::TriangleMesh sheet(int n, float size, float z0 = 0.0f, bool hole = false) {
  mesh::TriangleMesh m;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      m.positions.push_back(vec3(size * static_cast<float>(x) / static_cast<float>(n),
                                 size * static_cast<float>(y) / static_cast<float>(n), z0));
  const auto at = [&](int x, int y) { return static_cast<std::uint32_t>(y * (n + 1) + x); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      if (hole && x >= n / 3 && x < 2 * n / 3 && y >= n / 3 && y < 2 * n / 3) continue;
      m.triangles.push_back({at(x, y), at(x + 1, y), at(x + 1, y + 1)});
      m.triangles.push_back({at(x, y), at(x + 1, y + 1), at(x, y + 1)});
    }
  return m;
}

// Two parallel sheets `gap` apart, as one mesh (a thin part's two sides, not connected).
inline mesh::TriangleMesh two_sheets(int n, float size, float gap) {
  mesh::TriangleMesh a = sheet(n, size, 0.0f), b = sheet(n, size, gap);
  const auto offset = static_cast<std::uint32_t>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + offset, t[2] + offset, t[1] + offset});
  return a;
}

// A torus about the y axis, radii R and r.
inline mesh::TriangleMesh torus(int major, int minor, float R, float r) {
  mesh::TriangleMesh m;
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) {
      const float u = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(major);
      const float v = 2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(minor);
      m.positions.push_back(vec3((R + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                                 (R + r * std::cos(v)) * std::sin(u)));
    }
  const auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % major) * minor + (j % minor));
  };
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return m;
}

// An icosphere: the icosahedron's faces split `levels` times into four, every vertex projected to
// the sphere, so its triangles are nearly equal (vertex indices shared between faces).
inline mesh::TriangleMesh icosphere(int levels, float radius = 1.0f) {
  mesh::TriangleMesh m;
  const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;  // the golden ratio: the icosahedron's corners
  for (const auto& p : {vec3(-1, g, 0), vec3(1, g, 0), vec3(-1, -g, 0), vec3(1, -g, 0), vec3(0, -1, g), vec3(0, 1, g),
                        vec3(0, -1, -g), vec3(0, 1, -g), vec3(g, 0, -1), vec3(g, 0, 1), vec3(-g, 0, -1), vec3(-g, 0, 1)})
    m.positions.push_back(normalize(p) * radius);
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    const auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      if (const auto it = middle.find(key); it != middle.end()) return it->second;
      m.positions.push_back(normalize(m.positions[a] + m.positions[b]) * radius);
      return middle[key] = static_cast<std::uint32_t>(m.positions.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& t : m.triangles) {
      const std::uint32_t a = mid(t[0], t[1]), b = mid(t[1], t[2]), c = mid(t[2], t[0]);
      finer.insert(finer.end(), {{t[0], a, c}, {t[1], b, a}, {t[2], c, b}, {a, b, c}});
    }
    m.triangles = std::move(finer);
  }
  return m;
}

// An open tube about the y axis: radius r, from y = 0 to `height`, `around` x `along` squares.
inline mesh::TriangleMesh tube(int around, int along, float r, float height) {
  mesh::TriangleMesh m;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(around);
      m.positions.push_back(vec3(r * std::cos(a), height * static_cast<float>(j) / static_cast<float>(along), r * std::sin(a)));
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * around + (i % around)); };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {  // wound so that the normals point out
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return m;
}

}  // namespace proctex::surface::testing
