#pragma once
// Generated meshes for the surface tests: shapes whose true geometry is known.
#include <cmath>
#include <numbers>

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

}  // namespace proctex::surface::testing
