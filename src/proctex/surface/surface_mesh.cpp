#include "proctex/surface/surface_mesh.h"

#include "proctex/surface/weld.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <set>
#include <unordered_map>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"

namespace proctex::surface {
namespace {

std::string where(const Vec3f& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", static_cast<double>(p[0]),
                static_cast<double>(p[1]), static_cast<double>(p[2]));
  return text;
}

// Welds vertices at exactly the same position (+0 and -0 alike) and maps the triangles.
void weld(const mesh::TriangleMesh& in, SurfaceMesh& out) {
  for (std::size_t v = 0; v < in.positions.size(); ++v) {
    const Vec3f& p = in.positions[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw UserError(out.source + ": vertex " + std::to_string(v) + " has a position that is not a finite number");
  }
  WeldedPositions welded = weld_positions(in.positions);
  out.positions = std::move(welded.positions);
  const std::vector<std::uint32_t>& remap = welded.remap;
  out.triangles.reserve(in.triangles.size());
  std::set<std::array<std::uint32_t, 3>> seen;
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    std::array<std::uint32_t, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = in.triangles[t][static_cast<std::size_t>(c)];
      if (v >= in.positions.size())
        throw UserError(out.source + ": triangle " + std::to_string(t) + " refers to vertex " +
                        std::to_string(v) + ", but the mesh has " +
                        std::to_string(in.positions.size()) + " vertices");
      tri[static_cast<std::size_t>(c)] = remap[v];
    }
    std::array<std::uint32_t, 3> key = tri;
    std::sort(key.begin(), key.end());
    if (key[0] != key[1] && key[1] != key[2] && !seen.insert(key).second) {
      ++out.duplicate_triangles;
      continue;
    }
    out.triangles.push_back(tri);
  }
}

void measure(SurfaceMesh& m) {
  Vec3f lo = m.positions.empty() ? Vec3f{} : m.positions[0], hi = lo;
  for (const Vec3f& p : m.positions)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
  m.diagonal = length(hi - lo);
  // A triangle smaller than this (relative to the whole) has no usable plane: it is skipped by
  // sampling and walks, and its edges are boundaries.
  const double tiny = 1e-12 * static_cast<double>(m.diagonal) * m.diagonal;
  m.face_normals.resize(m.triangles.size());
  m.areas.resize(m.triangles.size());
  m.vertex_normals.assign(m.positions.size(), Vec3f{});
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3f n = cross(m.positions[tri[1]] - m.positions[tri[0]], m.positions[tri[2]] - m.positions[tri[0]]);
    const double area = 0.5 * static_cast<double>(length(n));
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    if (repeated || !(area > tiny)) {
      m.areas[t] = 0.0f;
      m.face_normals[t] = Vec3f{};
      ++m.degenerate_triangles;
      continue;
    }
    m.areas[t] = static_cast<float>(area);
    m.face_normals[t] = normalize(n);
    m.area += area;
    for (std::uint32_t v : tri) m.vertex_normals[v] = m.vertex_normals[v] + n;
  }
  for (Vec3f& n : m.vertex_normals) n = normalize(n);
  if (!(m.area > 0.0)) throw UserError(m.source + ": the mesh has no surface area (every triangle is degenerate)");
}

// Pairs the edges of non-degenerate triangles; a boundary edge has one triangle, a manifold
// interior edge two.
void connect(SurfaceMesh& m) {
  struct Edge {
    std::uint64_t key;
    std::uint32_t triangle;
    std::uint8_t edge;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * m.triangles.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    if (m.degenerate(t)) continue;
    for (std::uint8_t e = 0; e < 3; ++e) {
      const std::uint32_t a = m.triangles[t][e], b = m.triangles[t][(e + 1) % 3];
      edges.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), t, e});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
  });
  m.across.assign(m.triangles.size(), {kNone, kNone, kNone});
  m.rim.assign(m.triangles.size(), {false, false, false});
  std::size_t unique_edges = 0;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    ++unique_edges;
    if (j - i > 2) {
      if (m.nonmanifold_edges++ == 0) {
        const auto a = static_cast<std::uint32_t>(edges[i].key >> 32), b = static_cast<std::uint32_t>(edges[i].key);
        std::string list;
        for (std::size_t k = i; k < j; ++k) list += (k == i ? "" : ", ") + std::to_string(edges[k].triangle);
        m.first_nonmanifold = "the edge from " + where(m.positions[a]) + " to " + where(m.positions[b]) +
                              " is shared by " + std::to_string(j - i) + " triangles (" + list + ")";
      }
    } else if (j - i == 2) {
      m.across[edges[i].triangle][edges[i].edge] = edges[i + 1].triangle;
      m.across[edges[i + 1].triangle][edges[i + 1].edge] = edges[i].triangle;
    } else {
      ++m.boundary_edges;
      m.rim[edges[i].triangle][edges[i].edge] = true;
    }
    i = j;
  }
  if (m.nonmanifold_edges * 20 > unique_edges)
    throw UserError(m.source + ": not a surface: " + std::to_string(m.nonmanifold_edges) + " of its " +
                    std::to_string(unique_edges) + " edges are shared by three or more triangles; " +
                    m.first_nonmanifold);
  m.vertex_offsets.assign(m.positions.size() + 1, 0);
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    if (!m.degenerate(t))
      for (std::uint32_t v : m.triangles[t]) ++m.vertex_offsets[v + 1];
  for (std::size_t v = 0; v < m.positions.size(); ++v) m.vertex_offsets[v + 1] += m.vertex_offsets[v];
  m.vertex_triangles.resize(m.vertex_offsets.back());
  std::vector<std::uint32_t> fill(m.vertex_offsets.begin(), m.vertex_offsets.end() - 1);
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    if (!m.degenerate(t))
      for (std::uint32_t v : m.triangles[t]) m.vertex_triangles[fill[v]++] = t;
}

}  // namespace

Vec3f SurfaceMesh::normal_at(std::uint32_t t, const Vec3f& p) const {
  const Vec3f w = barycentric(*this, t, p);
  const auto& tri = triangles[t];
  const Vec3f n = normalize(vertex_normals[tri[0]] * w[0] + vertex_normals[tri[1]] * w[1] +
                            vertex_normals[tri[2]] * w[2]);
  return dot(n, face_normals[t]) > 0.0f ? n : face_normals[t];
}

Vec3f barycentric(const SurfaceMesh& mesh, std::uint32_t t, const Vec3f& p) {
  const Vec3f a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
  const Vec3f n = cross(b - a, c - a);
  const float inv = 1.0f / dot(n, n);
  const float wa = dot(cross(c - b, p - b), n) * inv;
  const float wb = dot(cross(a - c, p - c), n) * inv;
  return vec3(wa, wb, 1.0f - wa - wb);
}

Vec3f clamp_to_triangle(const SurfaceMesh& mesh, std::uint32_t t, const Vec3f& p) {
  Vec3f w = barycentric(mesh, t, p);
  if (w[0] >= 0.0f && w[1] >= 0.0f && w[2] >= 0.0f) {
    return mesh.corner(t, 0) * w[0] + mesh.corner(t, 1) * w[1] + mesh.corner(t, 2) * w[2];
  }
  // Outside: the closest point is on an edge; take the nearest of the three.
  Vec3f best{};
  float best_d = INFINITY;
  for (int e = 0; e < 3; ++e) {
    const Vec3f a = mesh.corner(t, e), b = mesh.corner(t, (e + 1) % 3);
    const Vec3f ab = b - a;
    const float s = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-30f), 0.0f, 1.0f);
    const Vec3f q = a + ab * s;
    const float d = dot(p - q, p - q);
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

SurfaceMesh prepare_surface(const mesh::TriangleMesh& mesh, std::string_view source) {
  SurfaceMesh out;
  out.source = std::string(source);
  if (mesh.triangles.empty()) throw UserError(out.source + ": the mesh has no triangles");
  weld(mesh, out);
  measure(out);
  connect(out);
  return out;
}

}  // namespace proctex::surface
