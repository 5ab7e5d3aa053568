#include "proctex/synth/surface_neighbourhood.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/transform.h"

namespace proctex::synth {

LevelMesh level_mesh(std::vector<Vec3f> positions, std::vector<Vec3f> normals,
                     std::vector<std::array<std::uint32_t, 3>> triangles) {
  LevelMesh m;
  m.positions = std::move(positions);
  m.normals = std::move(normals);
  m.triangles = std::move(triangles);
  m.offsets.assign(m.positions.size() + 1, 0);
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t) ++m.offsets[v + 1];
  for (std::size_t v = 0; v < m.positions.size(); ++v) m.offsets[v + 1] += m.offsets[v];
  m.vertex_triangles.resize(m.offsets.back());
  std::vector<std::uint32_t> fill(m.offsets.begin(), m.offsets.end() - 1);
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (std::uint32_t v : m.triangles[t]) m.vertex_triangles[fill[v]++] = t;
  return m;
}

void flatten(const LevelMesh& mesh, const FlatFrame& frame, const float* values, int channels,
             const std::vector<char>* coloured, float* out, std::uint8_t* known, FlattenScratch& scratch) {
  const int n = frame.side, r = n / 2;
  std::fill(out, out + static_cast<std::ptrdiff_t>(n) * n * channels, 0.0f);
  std::fill(known, known + static_cast<std::ptrdiff_t>(n) * n, std::uint8_t{0});
  const Vec3f origin = frame.at_point ? frame.point : mesh.positions[frame.centre];
  const Vec3f normal = frame.at_point ? frame.normal : mesh.normals[frame.centre];
  const Vec3f across = cross(normal, frame.along);
  // Flat coordinates in sample units: (x, y) = ((p - origin) . along, (p - origin) . across) / spacing.
  const float inverse = 1.0f / frame.spacing;
  const auto flat = [&](std::uint32_t v) {
    const Vec3f d = mesh.positions[v] - origin;
    return Vec2f{dot(d, frame.along) * inverse, dot(d, across) * inverse};
  };
  // Triangles reached from the centre across shared vertices, while some corner lies within the
  // grid's reach (its half-diagonal and a triangle's size) in space.
  const float reach = (static_cast<float>(r) * 1.5f + 2.0f) * frame.spacing;
  if (scratch.stamp.size() < mesh.triangles.size()) scratch.stamp.assign(mesh.triangles.size(), 0);
  if (++scratch.call == 0) {  // the counter wrapped: start the stamps again
    std::fill(scratch.stamp.begin(), scratch.stamp.end(), 0);
    scratch.call = 1;
  }
  scratch.queue.clear();
  for (std::uint32_t k = mesh.offsets[frame.centre]; k < mesh.offsets[frame.centre + 1]; ++k) {
    const std::uint32_t t = mesh.vertex_triangles[k];
    scratch.stamp[t] = scratch.call;
    scratch.queue.push_back(t);
  }
  for (std::size_t q = 0; q < scratch.queue.size(); ++q) {
    const std::uint32_t t = scratch.queue[q];
    const auto& tri = mesh.triangles[t];
    // Lay the triangle flat and fill the samples inside it (first come, first served among
    // triangles whose corners are all coloured: those nearer the centre across the mesh win where
    // the flattening folds).
    const Vec2f a = flat(tri[0]), b = flat(tri[1]), c = flat(tri[2]);
    const float area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (std::fabs(area) > 1e-12f) {
      const int x0 = std::max(-r, static_cast<int>(std::ceil(std::min({a[0], b[0], c[0]}) - 1e-4f)));
      const int x1 = std::min(r, static_cast<int>(std::floor(std::max({a[0], b[0], c[0]}) + 1e-4f)));
      const int y0 = std::max(-r, static_cast<int>(std::ceil(std::min({a[1], b[1], c[1]}) - 1e-4f)));
      const int y1 = std::min(r, static_cast<int>(std::floor(std::max({a[1], b[1], c[1]}) + 1e-4f)));
      const bool ready = !coloured || ((*coloured)[tri[0]] && (*coloured)[tri[1]] && (*coloured)[tri[2]]);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const std::size_t s = static_cast<std::size_t>(y + r) * static_cast<std::size_t>(n) + static_cast<std::size_t>(x + r);
          if (known[s] == 1) continue;
          const float px = static_cast<float>(x), py = static_cast<float>(y);
          const float wb = ((px - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (py - a[1])) / area;
          const float wc = ((b[0] - a[0]) * (py - a[1]) - (px - a[0]) * (b[1] - a[1])) / area;
          const float wa = 1.0f - wb - wc;
          constexpr float kEdge = -1e-4f;  // a sample on an edge belongs to either triangle
          if (wa < kEdge || wb < kEdge || wc < kEdge) continue;
          if (!ready) {
            known[s] = 2;  // covered, but not every corner is coloured yet: another triangle may be
            continue;
          }
          known[s] = 1;
          float* o = out + s * static_cast<std::size_t>(channels);
          for (int k = 0; k < channels; ++k)
            o[k] = wa * values[static_cast<std::size_t>(tri[0]) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(k)] +
                   wb * values[static_cast<std::size_t>(tri[1]) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(k)] +
                   wc * values[static_cast<std::size_t>(tri[2]) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(k)];
        }
    }
    // Onwards to the triangles around this one's corners that lie within reach.
    for (std::uint32_t v : tri) {
      const Vec3f d = mesh.positions[v] - origin;
      if (dot(d, d) > reach * reach) continue;
      for (std::uint32_t k = mesh.offsets[v]; k < mesh.offsets[v + 1]; ++k) {
        const std::uint32_t next = mesh.vertex_triangles[k];
        if (scratch.stamp[next] == scratch.call) continue;
        scratch.stamp[next] = scratch.call;
        scratch.queue.push_back(next);
      }
    }
  }
  for (int s = 0; s < n * n; ++s)
    if (known[s] == 2) known[s] = 0;
}

}  // namespace proctex::synth
