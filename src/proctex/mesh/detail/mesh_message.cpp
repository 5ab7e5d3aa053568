#include "proctex/mesh/detail/mesh_message.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "proctex/base/child_process.h"

namespace proctex::mesh::detail {
namespace {

constexpr char kMeshTag[4] = {'P', 'T', 'X', 'M'};
constexpr char kErrorTag[4] = {'P', 'T', 'X', 'E'};

struct MeshHeader {
  char tag[4];
  std::uint8_t any_uv, any_color, pad[2];
  std::uint64_t vertices, triangles;
};

template <class T>
bool send_array(int fd, const std::vector<T>& v) {
  return v.empty() || write_all(fd, v.data(), v.size() * sizeof(T));
}

// Reads arrays off the front of the bytes; fails (and stays failed) when too few are left.
struct Reader {
  std::string_view bytes;
  bool ok = true;
  template <class T>
  void array(std::vector<T>& v, std::uint64_t count) {
    if (!ok || count > bytes.size() / sizeof(T)) {
      ok = false;
      return;
    }
    v.resize(static_cast<std::size_t>(count));
    if (count > 0) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
    bytes.remove_prefix(v.size() * sizeof(T));
  }
};

}  // namespace

bool send_mesh(int fd, const MergedMesh& merged) {
  const TriangleMesh& m = merged.mesh;
  MeshHeader header{};
  std::memcpy(header.tag, kMeshTag, 4);
  header.any_uv = merged.any_uv, header.any_color = merged.any_color;
  header.vertices = m.positions.size(), header.triangles = m.triangles.size();
  return write_all(fd, &header, sizeof header) && send_array(fd, m.positions) && send_array(fd, m.normals) &&
         send_array(fd, m.uv) && send_array(fd, m.colors) && send_array(fd, merged.has_normal) &&
         send_array(fd, m.triangles);
}

bool send_error(int fd, const std::string& message) {
  return write_all(fd, kErrorTag, 4) && write_all(fd, message.data(), message.size());
}

std::optional<std::variant<MergedMesh, std::string>> receive(std::string_view bytes) {
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), kErrorTag, 4) == 0) return std::string(bytes.substr(4));
  MeshHeader header;
  if (bytes.size() < sizeof header) return std::nullopt;
  std::memcpy(&header, bytes.data(), sizeof header);
  if (std::memcmp(header.tag, kMeshTag, 4) != 0) return std::nullopt;
  Reader in{bytes.substr(sizeof header)};
  MergedMesh merged;
  TriangleMesh& m = merged.mesh;
  merged.any_uv = header.any_uv != 0, merged.any_color = header.any_color != 0;
  in.array(m.positions, header.vertices);
  in.array(m.normals, header.vertices);
  in.array(m.uv, header.vertices);
  in.array(m.colors, header.vertices);
  in.array(merged.has_normal, header.vertices);
  in.array(m.triangles, header.triangles);
  if (!in.ok || !in.bytes.empty()) return std::nullopt;
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t)
      if (v >= header.vertices) return std::nullopt;
  for (const Vec3f& p : m.positions)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return std::nullopt;
  return merged;
}

}  // namespace proctex::mesh::detail
