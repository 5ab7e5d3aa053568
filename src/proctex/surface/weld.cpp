#include "proctex/surface/weld.h"

#include <bit>
#include <cmath>
#include <unordered_map>

namespace proctex::surface {

namespace {

struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint32_t b : k.bits) h = (h ^ b) * 0x100000001b3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

WeldedPositions weld_positions(const std::vector<Vec3f>& positions) {
  WeldedPositions out;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> index;
  index.reserve(positions.size());
  out.remap.resize(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const Vec3f& p = positions[v];
    PositionKey key;
    for (int c = 0; c < 3; ++c) key.bits[c] = std::bit_cast<std::uint32_t>(p[c] + 0.0f);  // -0 as +0
    const auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (inserted) out.positions.push_back(p);
    out.remap[v] = it->second;
  }
  return out;
}

WeldedMesh weld(const mesh::TriangleMesh& mesh) {
  WeldedPositions w = weld_positions(mesh.positions);
  WeldedMesh out;
  out.mesh.positions = std::move(w.positions);
  out.remap = std::move(w.remap);
  const std::size_t n = mesh.positions.size();
  for (auto t : mesh.triangles) {
    for (auto& v : t)
      if (v < n) v = out.remap[v];
    out.mesh.triangles.push_back(t);
  }
  if (mesh.normals.size() == n) {
    out.mesh.normals.assign(out.mesh.positions.size(), Vec3f{});
    for (std::size_t v = 0; v < n; ++v) out.mesh.normals[out.remap[v]] = out.mesh.normals[out.remap[v]] + mesh.normals[v];
    for (Vec3f& normal : out.mesh.normals) {
      const float l = length(normal);
      if (l > 0.0f) normal = normal * (1.0f / l);
    }
  }
  return out;
}

}  // namespace proctex::surface
